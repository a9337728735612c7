#version 330 compatibility
// noise-bumped-sphere.frag
// ADS lighting with a normal perturbed by glman's Noise3.

uniform float	uNoiseAmp;	// how far (radians, roughly) the normal tilts
uniform float	uNoiseFreq;	// how many noise repeats per unit of model space
uniform float	uKa, uKd, uKs;	// ambient, diffuse, specular coefficients
uniform float	uShininess;	// specular exponent
uniform vec4	uColor;		// object colour
uniform sampler3D Noise3;	// glman's built-in noise: 4 octaves in rgba

in vec3 vMCposition;
in vec3 vN;
in vec3 vL;
in vec3 vE;

// Tilt normal n by angx radians about the x axis, then by angy about y.
vec3
RotateNormal( float angx, float angy, vec3 n )
{
	float cx = cos( angx );
	float sx = sin( angx );
	float cy = cos( angy );
	float sy = sin( angy );

	// rotate about x:
	float yp =  n.y*cx - n.z*sx;	// y'
	n.z      =  n.y*sx + n.z*cx;	// z'
	n.y      =  yp;

	// rotate about y:
	float xp =  n.x*cy + n.z*sy;	// x'
	n.z      = -n.x*sy + n.z*cy;	// z'
	n.x      =  xp;

	return normalize( n );
}

void
main( )
{
	// Each channel is one octave centred on .5, and the amplitudes halve
	// (.5, .25, .125, .0625), so the sum is centred on 2. -- subtract it:
	vec4 nvx = texture( Noise3, uNoiseFreq * vMCposition );
	float angx = nvx.r + nvx.g + nvx.b + nvx.a  -  2.;	// about -1. to +1.
	angx *= uNoiseAmp;

	// a second, different lookup for the other angle (offset in z):
	vec4 nvy = texture( Noise3, uNoiseFreq * vec3( vMCposition.xy, vMCposition.z + 0.5 ) );
	float angy = nvy.r + nvy.g + nvy.b + nvy.a  -  2.;
	angy *= uNoiseAmp;

	vec3 Normal = RotateNormal( angx, angy, normalize( vN ) );
	vec3 Light  = normalize( vL );
	vec3 Eye    = normalize( vE );

	vec3 ambient = uKa * uColor.rgb;

	float d = max( dot( Normal, Light ), 0. );	// only if the light can see the point
	vec3 diffuse = uKd * d * uColor.rgb;

	float s = 0.;
	if( dot( Normal, Light ) > 0. )			// only do specular if the light can see the point
	{
		vec3 ref = normalize( reflect( -Light, Normal ) );
		s = pow( max( dot( Eye, ref ), 0. ), uShininess );
	}
	vec3 specular = uKs * s * vec3( 1., 1., 1. );

	gl_FragColor = vec4( ambient + diffuse + specular, 1. );
}
