#version 330 compatibility
// Phong shading
// The chapter's Figure 6.5 (and 6.6: the specular rule comes from the state).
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
