#version 120
varying vec3 vNormal;
void main()
{
    gl_FragColor = gl_Color;
}
