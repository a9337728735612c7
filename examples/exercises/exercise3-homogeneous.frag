#version 330 compatibility
// exercise3-homogeneous.frag -- exercise 3: the ADS lighting function with
// homogeneous points throughout, so one function lights with a positional light
// (w = 1) and a directional one (w = 0, a point at infinity) from OpenGL's
// light state, uLightSource[0] (the GLIB file's Light 0), and uFrontMaterial.
//
// The vector from point A to point B in homogeneous coordinates is not B - A
// component by component (that gives w = B.w - A.w, and for a light at infinity
// the xyz of a point minus a direction). Scale each operand by the other's w:
//
//     toward(A, B) = B.xyz * A.w - A.xyz * B.w          (w: B.w A.w - A.w B.w = 0)
//
// For a surface point V (w = 1) and a light P this is P.xyz - V.xyz when
// P.w = 1, the usual L, and P.xyz when P.w = 0: the light's direction,
// the same at every point. Normalized, it is L either way.
//
// That is not yet enough: a light at infinity has no distance, so the
// attenuation 1 / (kc + kl d + kq d^2) must not be computed for it (length()
// of toward() would be |P.xyz|, a meaningless number). The further change: only
// a light with w != 0 is attenuated (OpenGL 2.1 section 2.14.1). The eye is a
// homogeneous point too: (0, 0, 0, 1) for a local viewer, as here, or (0, 0, 1, 0)
// for OpenGL's default infinite viewer, and toward() gives E for both.

in vec4 vColor;
in vec3 vNormal;
in vec3 vECpos;
out vec4 fFragColor;

const vec4 EYE = vec4( 0., 0., 0., 1. );    // a local viewer

vec3 toward( vec4 a, vec4 b )
{
    return b.xyz * a.w - a.xyz * b.w;
}

vec4 ADSLightModel( in vec3 myNormal, in vec4 myPosition )
{
    vec4 P = uLightSource[0].position;
    vec3 N = normalize( myNormal );
    vec3 L = normalize( toward( myPosition, P ) );
    vec3 E = normalize( toward( myPosition, EYE ) );

    float attenuation = 1.;
    if( P.w != 0. )
    {
        float d = length( P.xyz / P.w - myPosition.xyz / myPosition.w );
        attenuation = 1. / ( uLightSource[0].constantAttenuation + uLightSource[0].linearAttenuation * d
                           + uLightSource[0].quadraticAttenuation * d * d );
    }

    // The chapter's rule: attenuation does not act on the ambient light.
    vec3 ambient = uFrontMaterial.ambient.rgb * ( uLightModel.ambient.rgb + uLightSource[0].ambient.rgb );
    vec3 diffuse = attenuation * max( dot( N, L ), 0. ) * uFrontMaterial.diffuse.rgb * uLightSource[0].diffuse.rgb;
    vec3 specular = vec3( 0. );
    if( dot( N, L ) > 0. )
    {
        vec3 R = reflect( -L, N );
        specular = attenuation * pow( max( dot( R, E ), 0. ), uFrontMaterial.shininess )
                 * uFrontMaterial.specular.rgb * uLightSource[0].specular.rgb;
    }
    vec3 color = uFrontMaterial.emission.rgb + ambient + diffuse + specular;
    return vec4( clamp( color, 0., 1. ), uFrontMaterial.diffuse.a );
}

void main( )
{
    fFragColor = ADSLightModel( vNormal, vec4( vECpos, 1. ) );
}
