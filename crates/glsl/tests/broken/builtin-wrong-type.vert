#version 330 compatibility
uniform mat4 uNormalMatrix;
out vec3 vNormal;
void main()
{
    vNormal = aNormal;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
