#version 330 compatibility
// Course pattern: per-vertex ADS with slider uniforms and a light placed by sliders.
uniform float uKa, uKd, uKs;        // coefficients of each type of lighting
uniform vec4 uColor;                // object color
uniform vec4 uSpecularColor;        // light color
uniform float uShininess;           // specular exponent
uniform float uLightX, uLightY, uLightZ;

out vec4 vColor;

vec3 eyeLightPosition = vec3( uLightX, uLightY, uLightZ );

void
main( )
{
    vec4 ECposition = uModelViewMatrix * aVertex;
    vec3 Normal = normalize( uNormalMatrix * aNormal );
    vec3 Light = normalize( eyeLightPosition - ECposition.xyz );
    vec3 Eye = normalize( vec3( 0., 0., 0. ) - ECposition.xyz );

    vec4 ambient = uKa * uColor;
    float d = max( dot( Normal, Light ), 0. );
    vec4 diffuse = uKd * d * uColor;
    float s = 0.;
    if( dot( Normal, Light ) > 0. )
    {
        vec3 ref = normalize( 2. * Normal * dot( Normal, Light ) - Light );
        s = pow( max( dot( Eye, ref ), 0. ), uShininess );
    }
    vec4 specular = uKs * s * uSpecularColor;
    vColor = vec4( ambient.rgb + diffuse.rgb + specular.rgb, 1. );

    gl_Position = uModelViewProjectionMatrix * aVertex;
}
