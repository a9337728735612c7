#version 330 compatibility
// The chapter's flat shading (Figure 6.3): diffuse intensity through a flat out variable.
uniform float uLightX, uLightY, uLightZ;

flat out float vLightIntensity;

vec3 LightPosition = vec3( uLightX, uLightY, uLightZ );   // a global initialized from uniforms

void main()
{
    vec3 transNorm = normalize( vec3( uNormalMatrix * aNormal ) );
    vec3 ECposition = vec3( uModelViewMatrix * aVertex );
    vLightIntensity = dot( normalize( LightPosition - ECposition ), transNorm );
    vLightIntensity = abs( vLightIntensity );
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
