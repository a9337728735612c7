#version 330 compatibility
uniform float uAngle;
uniform float uLeftRight;
uniform float uWidth;
in vec4 vColor;
in float vLightIntensity;
in vec3 vECposition;
out vec4 fFragColor;
const vec4 LIGHTPOS = vec4( 0., 0., 40., 1. );
const float AMBCOEFF = 0.5;   // simulate ambient reflection coefficient
const float DIFFCOEFF = 0.6;  // simulate diffuse reflection coefficient

void main( )
{
    // stubs for data in system attribute variables
    // simulate MC light position
    vec3 ECLightTarget = vec3( uModelViewMatrix * vec4( uLeftRight, 0., 1.5, 1. ) );
    vec3 LightDirection = normalize( ECLightTarget - LIGHTPOS.xyz );
    vec3 EyeDirection = normalize( vECposition - LIGHTPOS.xyz );
    // Ambient only
    fFragColor = AMBCOEFF * vColor;
    float CutoffCosine = cos( radians( uAngle ) );
    float EdgeCosine = cos( radians( uAngle + uWidth ) );
    float LightCosine = dot( LightDirection, EyeDirection );
    float t = smoothstep( EdgeCosine, CutoffCosine, LightCosine );
    fFragColor += t * DIFFCOEFF * vLightIntensity * vColor;
    fFragColor.a = 1.;
}
