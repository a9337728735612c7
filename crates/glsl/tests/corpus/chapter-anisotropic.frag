#version 330 compatibility
uniform float uKa, uKd, uKs;
uniform float uShininess;
uniform vec4 uColor;
in vec3 vNs;
in vec3 vTs;
in vec3 vLs;
in vec3 vEs;
out vec4 fFragColor;

void main( )
{
    vec3 Normal = normalize( vNs );
    vec3 Tangent = normalize( vTs );
    vec3 Light = normalize( vLs );
    vec3 Eye = normalize( vEs );
    vec4 vColor = uColor;
    vec4 ambient = uKa * vColor;
    float d = max( dot( Normal, Light ), 0. );
    vec4 diffuse = uKd * d * vColor;
    float dl = dot( Tangent, Light );
    float de = dot( Tangent, Eye );
    float s = pow( max( dl * de + sqrt( 1. - dl * dl ) * sqrt( 1. - de * de ), 0. ), uShininess );
    vec4 specular = uKs * s * vec4( 1., 1., 1., 1. );
    if( d <= 0. )
        specular = vec4( 0. );
    fFragColor = vec4( ambient.rgb + diffuse.rgb + specular.rgb, 1. );
}
