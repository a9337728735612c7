#version 330 compatibility
// Written for shadelab's tests: each triangle shrunk toward its centroid
// (uShrink 1: as it is, 0: to a point), in clip coordinates.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

uniform float uShrink;
in vec3 vNormal[];
out vec3 gNormal;

vec4 Centroid;

void Produce(int i)
{
    gNormal = vNormal[i];
    gl_Position = Centroid + uShrink * (gl_in[i].gl_Position - Centroid);
    EmitVertex();
}

void main()
{
    Centroid = (gl_in[0].gl_Position + gl_in[1].gl_Position + gl_in[2].gl_Position) / 3.;
    Produce(0);
    Produce(1);
    Produce(2);
}
