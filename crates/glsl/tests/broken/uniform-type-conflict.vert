#version 330 compatibility
uniform float uK;
out vec3 vNormal;
void main()
{
    vNormal = uK * ( uNormalMatrix * aNormal );
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
