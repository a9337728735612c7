#version 330 compatibility
// Written for shadelab's tests: the silhouette of a closed mesh from each
// triangle and its neighbours (ObjAdj). An edge is drawn by the triangle
// that faces the eye when the neighbour across it faces away.
layout(triangles_adjacency) in;
layout(line_strip, max_vertices = 6) out;

out vec3 gColor;

bool Faces(vec4 a, vec4 b, vec4 c)
{
    vec2 p = a.xy / a.w;
    vec2 q = b.xy / b.w;
    vec2 r = c.xy / c.w;
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x) > 0.;
}

void main()
{
    vec4 v[6];
    for (int i = 0; i < 6; i++)
        v[i] = gl_ModelViewProjectionMatrix * gl_in[i].gl_Position;
    if (!Faces(v[0], v[2], v[4]))
        return;
    for (int e = 0; e < 3; e++) {
        int a = 2 * e;
        int b = (2 * e + 2) % 6;
        // The neighbour across (a, b) is (b, a, n), wound as (a, n, b).
        if (!Faces(v[a], v[a + 1], v[b])) {
            gColor = vec3(1.);
            gl_Position = v[a];
            EmitVertex();
            gl_Position = v[b];
            EmitVertex();
            EndPrimitive();
        }
    }
}
