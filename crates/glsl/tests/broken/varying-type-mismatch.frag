#version 330 compatibility
in vec4 vNormal;
out vec4 fFragColor;
void main()
{
    fFragColor = vNormal;
}
