#version 330 compatibility
uniform vec3 uK;
in vec3 vNormal;
out vec4 fFragColor;
void main()
{
    fFragColor = vec4( uK * vNormal, 1. );
}
