#version 330 compatibility
// exercise4-spot-ads.frag -- exercise 4: the chapter's fuzzy spot light (Figure
// 6.2) with the whole ADS light function: the specular term too, faded by the
// same spot factor as the diffuse one, so the highlight fades out with the
// fuzzy edge instead of ending at it.
//
// The spot, as in the chapter: the light sits at LIGHTPOS in eye coordinates,
// aimed at the model point (uLeftRight, 0, 1.5); uAngle is the cutoff in
// degrees and the edge is a smoothstep uWidth degrees wide centred on it
// (uWidth 0: OpenGL's hard edge). The ambient light is always present ("The
// color always includes the ambient light").

uniform float uKa, uKd, uKs;    // ambient, diffuse, specular coefficients
uniform float uShininess;
uniform float uAngle;           // cutoff, degrees
uniform float uLeftRight;       // where the light aims
uniform float uWidth;           // the fuzzy edge, degrees

in vec4 vColor;
in vec3 vNormal;
in vec3 vECpos;
out vec4 fFragColor;

const vec4 LIGHTPOS = vec4( 0., 0., 40., 1. );

// 1 inside the cone, 0 outside, the smoothstep between them across the edge.
float SpotFactor( vec3 L )
{
    vec3 ECLightTarget = vec3( uModelViewMatrix * vec4( uLeftRight, 0., 1.5, 1. ) );
    vec3 LightDirection = normalize( ECLightTarget - LIGHTPOS.xyz );
    float LightCosine = dot( -L, LightDirection );
    if( uWidth <= 0. )
        return LightCosine >= cos( radians( uAngle ) ) ? 1. : 0.;
    float OuterCosine = cos( radians( clamp( uAngle + 0.5 * uWidth, 0., 180. ) ) );
    float InnerCosine = cos( radians( clamp( uAngle - 0.5 * uWidth, 0., 180. ) ) );
    return smoothstep( OuterCosine, InnerCosine, LightCosine );
}

vec3 ADSLightModel( in vec3 myNormal, in vec3 myPosition )
{
    vec3 N = normalize( myNormal );
    vec3 L = normalize( LIGHTPOS.xyz - myPosition );
    vec3 E = normalize( vec3( 0., 0., 0. ) - myPosition );
    float spot = SpotFactor( L );

    vec3 ambient = uKa * vColor.rgb;
    vec3 diffuse = spot * uKd * max( dot( N, L ), 0. ) * vColor.rgb;
    vec3 specular = vec3( 0. );
    if( dot( N, L ) > 0. )
    {
        vec3 R = reflect( -L, N );
        specular = spot * uKs * pow( max( dot( R, E ), 0. ), uShininess ) * vec3( 1., 1., 1. );
    }
    return clamp( ambient + diffuse + specular, 0., 1. );
}

void main( )
{
    fFragColor = vec4( ADSLightModel( vNormal, vECpos ), vColor.a );
}
