#version 120
varying vec3 vNormal;
void main()
{
    gl_FragColor = gl_Fog.color * max( dot( normalize( vNormal ), vec3( 0., 0., 1. ) ), 0. );
}
