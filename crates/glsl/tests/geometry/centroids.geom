#version 330 compatibility
// Written for shadelab's tests: each triangle's centroid as a point.
layout(triangles) in;
layout(points, max_vertices = 1) out;

out vec3 gColor;

void main()
{
    gColor = vec3(1.);
    gl_Position = gl_ModelViewProjectionMatrix * ((gl_in[0].gl_Position + gl_in[1].gl_Position + gl_in[2].gl_Position) / 3.);
    EmitVertex();
}
