#version 400 compatibility
// Written for shadelab's tests: one colour, whatever the varyings.
void main()
{
    gl_FragColor = vec4(1., .5, 0., 1.);
}
