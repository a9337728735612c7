#version 330 compatibility
in vec3 aWobble;
out vec3 vNormal;
void main()
{
    vNormal = aWobble;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
