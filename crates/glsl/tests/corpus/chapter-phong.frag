#version 330 compatibility
// Phong shading: the chapter's ADSLightModel per fragment, with the half-angle
// alternative of Figure 6.6 on a slider.
uniform float uShininess;
uniform bool uHalfAngle;

in vec3 vNormal;
in vec3 vECpos;
out vec4 fFragColor;

vec3 ADSLightModel( in vec3 myNormal, in vec3 myPosition )
{
    const vec3 myLightPosition = vec3( 1., 0.5, 0. );
    const vec3 myLightAmbient = vec3( 0.2, 0.2, 0.2 );
    const vec3 myLightDiffuse = vec3( 1., 1., 1. );
    const vec3 myLightSpecular = vec3( 1., 1., 1. );
    const vec3 myMaterialAmbient = vec3( 1., 0.5, 0. );
    const vec3 myMaterialDiffuse = vec3( 1., 0.5, 0. );
    const vec3 myMaterialSpecular = vec3( 0.6, 0.6, 0.6 );
    vec3 norm = normalize( myNormal );
    vec3 lightv = normalize( myLightPosition - myPosition );
    vec3 viewv = normalize( vec3( 0., 0., 0. ) - myPosition );
    vec3 refl = reflect( vec3( 0., 0., 0. ) - lightv, norm );
    vec3 ambient = myMaterialAmbient * myLightAmbient;
    vec3 diffuse = max( 0.0, dot( lightv, norm ) ) * myMaterialDiffuse * myLightDiffuse;
    float cosine = uHalfAngle ? dot( norm, normalize( lightv + viewv ) ) : dot( viewv, refl );
    vec3 specular = vec3( 0.0 );
    if( dot( lightv, norm ) > 0.0 )
        specular = pow( max( 0.0, cosine ), uShininess ) * myMaterialSpecular * myLightSpecular;
    return clamp( ambient + diffuse + specular, 0.0, 1.0 );
}

void main()
{
    fFragColor = vec4( ADSLightModel( vNormal, vECpos ), 1. );
}
