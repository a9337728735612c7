#version 330 compatibility
in vec3 vNormal;
out vec4 fFragColor;
void main()
{
    gl_FragColor = vec4( vNormal, 1. );
    fFragColor = vec4( 1. );
}
