#version 330 compatibility
// Spot and fuzzy spot lights with the whole ADS function
// The chapter's exercise 4: Phong shading whose lights may be spots, hard or fuzzy
// (uLightSource[i].spotEdgeWidth > 0: the smoothstep edge), the specular term faded by the spot factor too.
// The vertex shader sets up the normal and the eye-coordinate position; the fragment
// shader lights each fragment.

out vec3 vNormal;
out vec3 vECpos;
out vec2 vTexCoord;

#include "lib/normalize.glsl"

void main( )
{
    vNormal = normalizeOrZero( uNormalMatrix * aNormal );
    vECpos = ( uModelViewMatrix * aVertex ).xyz;
    vTexCoord = aTexCoord0.st;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
