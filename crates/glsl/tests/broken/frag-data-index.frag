#version 120
varying vec3 vNormal;
void main()
{
    gl_FragData[1] = vec4( vNormal, 1. );
}
