#version 330 compatibility
// The chapter's fuzzy spot light (Figure 6.2, bottom): the vertex shader's three jobs.
out vec4 vColor;
out float vLightIntensity;
out vec3 vECposition;

const vec3 LIGHTPOS = vec3( 0., 0., 40. );

void main()
{
    vColor = aColor;
    vECposition = ( uModelViewMatrix * aVertex ).xyz;
    vec3 transNorm = normalize( uNormalMatrix * aNormal );
    vLightIntensity = max( dot( normalize( LIGHTPOS - vECposition ), transNorm ), 0. );
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
