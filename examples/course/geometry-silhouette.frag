#version 330 compatibility
// geometry-silhouette.frag -- the outline's colour.

uniform vec3 uLineColor;

void main()
{
    gl_FragColor = vec4(uLineColor, 1.);
}
