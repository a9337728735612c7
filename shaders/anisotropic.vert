#version 330 compatibility
// Anisotropic shading
// The chapter's Figure 6.7: Phong's set-up plus the eye-space tangent (tangents transform with the
// model-view, normals with its inverse transpose).
// The vertex shader sets up the normal and the eye-coordinate position; the fragment
// shader lights each fragment.

out vec3 vNormal;
out vec3 vECpos;
out vec3 vTangent;
out vec2 vTexCoord;

#include "lib/normalize.glsl"

void main( )
{
    vNormal = normalizeOrZero( uNormalMatrix * aNormal );
    vECpos = ( uModelViewMatrix * aVertex ).xyz;
    vTangent = normalizeOrZero( mat3( uModelViewMatrix ) * aTangent );
    vTexCoord = aTexCoord0.st;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
