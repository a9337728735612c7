#version 330 compatibility
in vec3 vNormal;
out vec4 fFragColor;
void main()
{
    vec3 n = normalize( vNormal )
    fFragColor = vec4( n, 1. );
}
