#version 330 compatibility
// timer-pattern.frag
// Spiral stripes whose phase moves with glman's Timer, lit with ADS.

uniform float	Timer;		// glman's clock: 0. -> 1. every period
uniform float	uNumStripes;	// stripes around the ring (keep it whole)
uniform float	uTwist;		// turns each stripe makes around the tube (keep it whole)
uniform float	uWidth;		// fraction of each period that is coloured
uniform float	uBlend;		// width of the smoothstep edge
uniform vec4	uColor;		// stripe colour (the rest is white)
uniform float	uKa, uKd, uKs;
uniform float	uShininess;

in vec2 vST;
in vec3 vN;
in vec3 vL;
in vec3 vE;

void
main( )
{
	// the stripe phase: uNumStripes periods around the ring, sheared by the
	// tube angle to make a spiral, and pushed along by the Timer:
	float phase = uNumStripes * vST.s  +  uTwist * vST.t  -  Timer;
	float f = fract( phase );			// 0. to 1. within one stripe period

	// 1. inside the stripe (f < uWidth), 0. outside, blended at both edges:
	float inStripe = smoothstep( 0., uBlend, f )  -  smoothstep( uWidth, uWidth + uBlend, f );
	vec3 myColor = mix( vec3( 1., 1., 1. ), uColor.rgb, inStripe );

	vec3 Normal = normalize( vN );
	vec3 Light  = normalize( vL );
	vec3 Eye    = normalize( vE );

	vec3 ambient = uKa * myColor;

	float d = max( dot( Normal, Light ), 0. );
	vec3 diffuse = uKd * d * myColor;

	float s = 0.;
	if( dot( Normal, Light ) > 0. )
	{
		vec3 ref = normalize( reflect( -Light, Normal ) );
		s = pow( max( dot( Eye, ref ), 0. ), uShininess );
	}
	vec3 specular = uKs * s * vec3( 1., 1., 1. );

	gl_FragColor = vec4( ambient + diffuse + specular, 1. );
}
