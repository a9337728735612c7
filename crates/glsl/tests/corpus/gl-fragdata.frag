#version 110
varying vec3 vN;
uniform vec3 uLight;

void main()
{
    gl_FragData[0] = vec4( vec3( max( dot( normalize( vN ), normalize( uLight ) ), 0. ) ), 1. );
}
