#version 400 compatibility
// Written for shadelab's tests: the vertex in object coordinates, for a
// geometry shader that transforms what it emits itself.
out vec3 vNormal;

void main()
{
    vNormal = gl_Normal;
    gl_Position = gl_Vertex;
}
