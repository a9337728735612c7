#version 330 compatibility
// textured-obj.frag
// ADS lighting where the texture gives the ambient and diffuse colour.

uniform sampler2D uTexUnit;	// the image on texture unit 5 (see the GLIB file)
uniform float	uKa, uKd, uKs;	// ambient, diffuse, specular coefficients
uniform float	uShininess;	// specular exponent

in vec2 vST;
in vec3 vN;
in vec3 vL;
in vec3 vE;

void
main( )
{
	vec3 texColor = texture( uTexUnit, vST ).rgb;

	vec3 Normal = normalize( vN );
	vec3 Light  = normalize( vL );
	vec3 Eye    = normalize( vE );

	vec3 ambient = uKa * texColor;

	float d = max( dot( Normal, Light ), 0. );
	vec3 diffuse = uKd * d * texColor;

	float s = 0.;
	if( dot( Normal, Light ) > 0. )		// only do specular if the light can see the point
	{
		vec3 ref = normalize( reflect( -Light, Normal ) );
		s = pow( max( dot( Eye, ref ), 0. ), uShininess );
	}
	vec3 specular = uKs * s * vec3( 1., 1., 1. );	// white: the light's colour

	gl_FragColor = vec4( ambient + diffuse + specular, 1. );
}
