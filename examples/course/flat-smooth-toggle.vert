#version 330 compatibility
// flat-smooth-toggle.vert
// ADS lighting per vertex; the colour goes out twice, flat and smooth.

uniform float	uKa, uKd, uKs;	// ambient, diffuse, specular coefficients
uniform float	uShininess;	// specular exponent
uniform vec4	uColor;		// object colour

flat out vec3 vColorFlat;	// one colour per triangle (the provoking vertex's)
     out vec3 vColorSmooth;	// blended across the triangle

const vec3 LIGHTPOSITION = vec3( 5., 5., 5. );	// eye coordinates

void
main( )
{
	vec4 ECposition = gl_ModelViewMatrix * gl_Vertex;
	vec3 Normal = normalize( gl_NormalMatrix * gl_Normal );
	vec3 Light  = normalize( LIGHTPOSITION - ECposition.xyz );
	vec3 Eye    = normalize( vec3( 0., 0., 0. ) - ECposition.xyz );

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

	vec3 color = ambient + diffuse + specular;
	vColorFlat   = color;
	vColorSmooth = color;

	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
