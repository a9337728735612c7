#version 330 compatibility
in vec3 vNormal;
out vec4 fFragColor;
void main()
{
    float d = dot( vNormal, vec4( 1. ) );
    fFragColor = vec4( d );
}
