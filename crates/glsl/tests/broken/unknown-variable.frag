#version 330 compatibility
in vec3 vNormal;
out vec4 fFragColor;
void main()
{
    fFragColor = vec4( normalize( vNormal ), 1. ) * vColour;
}
