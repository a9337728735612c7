#version 330 compatibility
// two-pass-scene.frag -- per-fragment ADS lighting (the first pass).

uniform float uKa, uKd, uKs, uShininess;
uniform vec4 uColor;

in vec3 vN;
in vec3 vL;
in vec3 vE;

void
main( )
{
	vec3 Normal = normalize( vN );
	vec3 Light = normalize( vL );
	vec3 Eye = normalize( vE );
	if( !gl_FrontFacing )
		Normal = -Normal;

	vec3 ambient = uKa * uColor.rgb;
	float d = max( dot( Normal, Light ), 0. );
	vec3 diffuse = uKd * d * uColor.rgb;
	float s = 0.;
	if( dot( Normal, Light ) > 0. )
	{
		vec3 ref = normalize( reflect( -Light, Normal ) );
		s = pow( max( dot( Eye, ref ), 0. ), uShininess );
	}
	vec3 specular = uKs * s * vec3( 1., 1., 1. );
	gl_FragColor = vec4( ambient + diffuse + specular, 1. );
}
