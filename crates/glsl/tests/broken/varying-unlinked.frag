#version 330 compatibility
in vec3 vNormal;
in vec3 vECpos;
out vec4 fFragColor;
void main()
{
    fFragColor = vec4( vNormal + vECpos, 1. );
}
