#version 330 compatibility
// geometry-explode.vert -- the vertex and its normal, in eye coordinates,
// for the geometry shader to move.

out vec3 vNormal;

void main()
{
    vNormal = normalize(gl_NormalMatrix * gl_Normal);
    gl_Position = gl_ModelViewMatrix * gl_Vertex;
}
