#version 330 compatibility
// The chapter's spot light (Figure 6.2)
// The vertex shader does the three things the chapter lists: it passes the colour (here the
// material's, which the Program line's uKa/uKd scale), sets vLightIntensity with the diffuse
// intensity max(N.L, 0) toward the spot light at this vertex (and vBackLightIntensity, the back
// side's, for two-sided lighting), and passes the eye-coordinate position vECpos. The fragment
// shader computes the spot factor (hard, or the fuzzy smoothstep edge) at each fragment.
// crates/raster: programs::Spot.

out float vLightIntensity;
out float vBackLightIntensity;
out vec3 vNormal;
out vec3 vECpos;
out vec2 vTexCoord;

#include "lib/ads.glsl"

void main( )
{
    vECpos = ( uModelViewMatrix * aVertex ).xyz;
    vNormal = normalizeOrZero( uNormalMatrix * aNormal );
    vec3 L = lightVector( 0, vECpos ).xyz;
    vLightIntensity = uLightCount > 0 ? lambert( vNormal, L ) : 0.;
    vBackLightIntensity = uLightCount > 0 ? lambert( uTwoSided != 0 ? -vNormal : vNormal, L ) : 0.;
    vTexCoord = aTexCoord0.st;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
