#version 120
varying vec3 vNormal;
void main()
{
    gl_FragColor = gl_FrontLightProduct[0].diffuse * max( dot( normalize( vNormal ), vec3( 0., 0., 1. ) ), 0. );
}
