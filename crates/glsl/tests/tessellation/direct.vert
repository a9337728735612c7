#version 400 compatibility
// Written for shadelab's tests: the untessellated triangle.
void main()
{
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
