#version 330 compatibility
// two-pass-toon.frag -- toon shading and Sobel outlines of the first pass's image.

uniform sampler2D uImageUnit;	// the first pass's image (texture unit 5)
uniform float uLevels;		// brightness bands
uniform float uEdge;		// Sobel magnitude that counts as an outline
uniform float uSize;		// the texture's size in texels

in vec2 vST;

// Brightness of the texel (i, j) texels away from vST.
float
luma( float i, float j )
{
	vec3 rgb = texture( uImageUnit, vST + vec2( i, j ) / uSize ).rgb;
	return dot( rgb, vec3( .299, .587, .114 ) );
}

void
main( )
{
	// Toon: the brightness cut into uLevels bands, the hue kept.
	vec3 rgb = texture( uImageUnit, vST ).rgb;
	float l = luma( 0., 0. );
	float banded = floor( l * uLevels + .5 ) / uLevels;
	vec3 toon = l > 0. ? min( rgb * ( banded / l ), vec3( 1. ) ) : rgb;

	float gx = -luma( -1., -1. ) - 2. * luma( -1., 0. ) - luma( -1., 1. )
		  + luma( 1., -1. ) + 2. * luma( 1., 0. ) + luma( 1., 1. );
	float gy = -luma( -1., -1. ) - 2. * luma( 0., -1. ) - luma( 1., -1. )
		  + luma( -1., 1. ) + 2. * luma( 0., 1. ) + luma( 1., 1. );
	float edge = length( vec2( gx, gy ) );

	gl_FragColor = vec4( edge > uEdge ? vec3( 0. ) : toon, 1. );
}
