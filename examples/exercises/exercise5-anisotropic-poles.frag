#version 330 compatibility
// exercise5-anisotropic-poles.frag -- exercise 5: the chapter's anisotropic shading
// (Figure 6.7) with the reflection toward the poles. The specular term is
//
//     dl = T.L,  de = T.E,  S = Ls * Ms * (dl*de + sqrt(1 - dl*dl) * sqrt(1 - de*de))^SH
//
// with T now the tangent along the polar arc (glman's Tangent) instead of the one
// around the axis, and, as in the chapter, the colour vColor used for all three
// terms of the ADS model.

uniform float uKa, uKd, uKs;    // ambient, diffuse, specular coefficients
uniform float uShininess;
uniform float uLightX, uLightY, uLightZ;    // the light, in eye coordinates

in vec4 vColor;
in vec3 vNormal;
in vec3 vTangent;
in vec3 vECpos;
out vec4 fFragColor;

void main( )
{
    vec3 N = normalize( vNormal );
    vec3 T = normalize( vTangent );
    vec3 L = normalize( vec3( uLightX, uLightY, uLightZ ) - vECpos );
    vec3 E = normalize( vec3( 0., 0., 0. ) - vECpos );

    vec3 ambient = uKa * vColor.rgb;
    float d = max( dot( N, L ), 0. );
    vec3 diffuse = uKd * d * vColor.rgb;

    float dl = dot( T, L );
    float de = dot( T, E );
    float cosine = dl * de + sqrt( max( 1. - dl * dl, 0. ) ) * sqrt( max( 1. - de * de, 0. ) );
    vec3 specular = vec3( 0. );
    if( dot( N, L ) > 0. )
        specular = uKs * pow( max( cosine, 0. ), uShininess ) * vColor.rgb;

    fFragColor = vec4( clamp( ambient + diffuse + specular, 0., 1. ), vColor.a );
}
