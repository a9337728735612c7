#version 330 compatibility
out vec3 vNormal;
void main()
{
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
