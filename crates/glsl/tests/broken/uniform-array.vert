#version 330 compatibility
uniform float uWeights[];
out vec3 vNormal;
void main()
{
    vNormal = uWeights[0] * aNormal;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
