#version 330 compatibility
// Written for shadelab's tests: a line along each vertex's normal
// (uLength long, object coordinates), drawn as line strips.
layout(triangles) in;
layout(line_strip, max_vertices = 6) out;

uniform float uLength;
in vec3 vNormal[3];
out vec3 gColor;

void main()
{
    for (int i = 0; i < 3; i++) {
        vec4 p = gl_in[i].gl_Position;
        gColor = vec3(1., 1., 0.);
        gl_Position = gl_ModelViewProjectionMatrix * p;
        EmitVertex();
        gColor = vec3(0., 1., 1.);
        gl_Position = gl_ModelViewProjectionMatrix * (p + vec4(uLength * vNormal[i], 0.));
        EmitVertex();
        EndPrimitive();
    }
}
