#version 400 compatibility
// Written for shadelab's tests: a colour per copy.
flat in int gCopy;
out vec4 fFragColor;

void main()
{
    fFragColor = vec4(1., float(gCopy) / 4., 0., 1.);
}
