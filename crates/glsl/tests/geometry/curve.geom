#version 330 compatibility
// Written for shadelab's tests: a Catmull-Rom curve from the second vertex
// to the third, the first and the fourth its neighbours (LinesAdjacency),
// in uSegments pieces.
layout(lines_adjacency) in;
layout(line_strip, max_vertices = 65) out;

uniform int uSegments;
out vec3 gColor;

void main()
{
    vec4 p0 = gl_in[0].gl_Position;
    vec4 p1 = gl_in[1].gl_Position;
    vec4 p2 = gl_in[2].gl_Position;
    vec4 p3 = gl_in[3].gl_Position;
    for (int k = 0; k <= uSegments; k++) {
        float t = float(k) / float(uSegments);
        vec4 p = 0.5 * (2. * p1 + (p2 - p0) * t + (2. * p0 - 5. * p1 + 4. * p2 - p3) * t * t
                        + (3. * p1 - p0 - 3. * p2 + p3) * t * t * t);
        gColor = vec3(t, 1., 0.);
        gl_Position = gl_ModelViewProjectionMatrix * vec4(p.xyz, 1.);
        EmitVertex();
    }
}
