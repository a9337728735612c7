#version 330 compatibility
uniform float uLightX, uLightY;
out vec3 vNormal;

vec3 LightPos = vec3( uLightX, uLightY, uLightZ );

void main()
{
    vNormal = normalize( LightPos ) + aNormal;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
