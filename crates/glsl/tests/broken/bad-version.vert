#version 999
out vec3 vNormal;
void main()
{
    vNormal = aNormal;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
