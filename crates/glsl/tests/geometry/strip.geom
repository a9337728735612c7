#version 330 compatibility
// Written for shadelab's tests: a window-filling quad as one strip of four
// vertices, each with its number as a flat output: a triangle's colour
// says which vertex provoked it.
layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;

flat out int gIndex;

void main()
{
    for (int i = 0; i < 4; i++) {
        gIndex = i;
        gl_Position = vec4(float(i % 2) * 2. - 1., float(i / 2) * 2. - 1., 0., 1.);
        EmitVertex();
    }
}
