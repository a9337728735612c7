#version 330 compatibility
// flat-smooth-toggle.frag
// Picks the flat or the smooth copy of the per-vertex colour.

uniform bool uFlat;		// the check box

flat in vec3 vColorFlat;
     in vec3 vColorSmooth;

void
main( )
{
	vec3 color;
	if( uFlat )
		color = vColorFlat;
	else
		color = vColorSmooth;

	gl_FragColor = vec4( color, 1. );
}
