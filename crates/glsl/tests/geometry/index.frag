#version 330 compatibility
// Written for shadelab's tests: the provoking vertex's number, in red.
flat in int gIndex;

void main()
{
    gl_FragColor = vec4(float(gIndex) / 4., 0., 0., 1.);
}
