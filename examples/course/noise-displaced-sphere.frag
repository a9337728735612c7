#version 120
// noise-displaced-sphere.frag
// Ambient plus diffuse lighting with the sphere's own normal.

uniform vec4 uColor;

varying vec3 vN;
varying vec3 vL;

void
main( )
{
	float d = max( dot( normalize( vN ), normalize( vL ) ), 0. );
	gl_FragColor = vec4( ( .2 + .8 * d ) * uColor.rgb, 1. );
}
