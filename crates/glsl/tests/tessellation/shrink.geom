#version 400 compatibility
// Written for shadelab's tests: each tessellated triangle shrunk toward
// its centroid by uShrink (1: as it came), after the evaluation shader.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

uniform float uShrink;
in vec3 teCoord[];
out vec3 gCoord;

void main()
{
    vec4 centre = (gl_in[0].gl_Position + gl_in[1].gl_Position + gl_in[2].gl_Position) / 3.;
    for (int i = 0; i < 3; i++) {
        gCoord = teCoord[i];
        gl_Position = centre + uShrink * (gl_in[i].gl_Position - centre);
        EmitVertex();
    }
}
