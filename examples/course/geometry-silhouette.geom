#version 330 compatibility
// geometry-silhouette.geom -- draws the silhouette edges of a closed mesh.
// ObjAdj gives each triangle with its three neighbours: corners 0, 2, 4
// are the triangle, and 1, 3, 5 the far corners of the triangles across
// its edges (0-2, 2-4, 4-0). An edge is on the silhouette when this
// triangle faces the eye and the one across the edge faces away; only the
// front triangle draws it, so each edge is drawn once. WebGPU draws lines
// one pixel wide only, so each edge is drawn as a thin quad instead: a
// strip of four vertices, uWidth either side of the edge on the screen.
layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 12) out;

uniform float uWidth;     // half the outline's width, in units of the window's half height
uniform float uLift;      // how far the outline is lifted toward the eye (depth units)

// Whether the triangle (a, b, c) is counter-clockwise on the screen.
bool FacesEye(vec4 a, vec4 b, vec4 c)
{
    vec2 p = a.xy / a.w;
    vec2 q = b.xy / b.w;
    vec2 r = c.xy / c.w;
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x) > 0.;
}

// A corner of the quad: p moved `side` on the screen, lifted toward the eye.
void Corner(vec4 p, vec2 side)
{
    gl_Position = vec4(p.xy + side * p.w, p.z - uLift * p.w, p.w);
    EmitVertex();
}

void Edge(vec4 a, vec4 b)
{
    vec2 along = b.xy / b.w - a.xy / a.w;
    vec2 side = uWidth * normalize(vec2(-along.y, along.x));
    Corner(a, -side);
    Corner(a, side);
    Corner(b, -side);
    Corner(b, side);
    EndPrimitive();
}

void main()
{
    if (!FacesEye(gl_in[0].gl_Position, gl_in[2].gl_Position, gl_in[4].gl_Position))
        return;
    for (int e = 0; e < 3; e++) {
        int a = 2 * e;
        int b = (2 * e + 2) % 6;
        // The neighbour across (a, b) is wound (b, a, far), i.e. (a, far, b).
        if (!FacesEye(gl_in[a].gl_Position, gl_in[a + 1].gl_Position, gl_in[b].gl_Position))
            Edge(gl_in[a].gl_Position, gl_in[b].gl_Position);
    }
}
