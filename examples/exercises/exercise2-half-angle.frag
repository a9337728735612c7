#version 330 compatibility
// exercise2-half-angle.frag -- exercise 2: the chapter's ADS lighting function
// with the specular term computed from the half-angle vector H (uHalfAngle
// checked) or from the reflection vector R (unchecked), at each fragment.
//
//   reflection:  S = Ls * Ms * max(R.E, 0)^SH,  R = reflect(-L, N) = 2(N.L)N - L
//   half-angle:  S = Ls * Ms * max(N.H, 0)^SH,  H = normalize(L + E)
//
// and, as OpenGL does, no highlight where N.L <= 0 (a face turned from the light).

uniform float uKa, uKd, uKs;            // ambient, diffuse, specular coefficients
uniform float uShininess;               // SH, on a slider
uniform float uLightX, uLightY, uLightZ;    // the light, in eye coordinates
uniform bool  uHalfAngle;               // H instead of R

in vec4 vColor;
in vec3 vNormal;
in vec3 vECpos;
out vec4 fFragColor;

vec3 ADSLightModel( in vec3 myNormal, in vec3 myPosition )
{
    vec3 myLightPosition = vec3( uLightX, uLightY, uLightZ );
    vec3 N = normalize( myNormal );
    vec3 L = normalize( myLightPosition - myPosition );
    vec3 E = normalize( vec3( 0., 0., 0. ) - myPosition );    // a local viewer

    vec3 ambient = uKa * vColor.rgb;
    vec3 diffuse = uKd * max( dot( N, L ), 0. ) * vColor.rgb;

    float cosine;
    if( uHalfAngle )
    {
        vec3 H = normalize( L + E );
        cosine = dot( N, H );
    }
    else
    {
        vec3 R = reflect( -L, N );
        cosine = dot( R, E );
    }
    vec3 specular = vec3( 0. );
    if( dot( N, L ) > 0. )
        specular = uKs * pow( max( cosine, 0. ), uShininess ) * vec3( 1., 1., 1. );

    return clamp( ambient + diffuse + specular, 0., 1. );
}

void main( )
{
    fFragColor = vec4( ADSLightModel( vNormal, vECpos ), vColor.a );
}
