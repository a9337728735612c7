#version 400 compatibility
// Written for shadelab's tests: the corner as it is, for the control shader.
out vec3 vPosition;

void main()
{
    vPosition = gl_Vertex.xyz;
    gl_Position = gl_Vertex;
}
