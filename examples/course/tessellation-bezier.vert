#version 400 compatibility
// tessellation-bezier.vert -- hands each control point on as it is, in
// object coordinates: the tessellation shaders do the rest.

void main()
{
    gl_Position = gl_Vertex;
}
