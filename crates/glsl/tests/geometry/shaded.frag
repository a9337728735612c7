#version 330 compatibility
// Written for shadelab's tests: the normal's components as the colour.
in vec3 gNormal;

void main()
{
    gl_FragColor = vec4(abs(normalize(gNormal)), 1.);
}
