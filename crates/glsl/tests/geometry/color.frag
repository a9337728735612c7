#version 330 compatibility
// Written for shadelab's tests: the geometry shader's colour.
in vec3 gColor;

void main()
{
    gl_FragColor = vec4(gColor, 1.);
}
