#version 330 compatibility
// Exact shading
// The chapter's "exact normals at each pixel": the fragment shader asks the analytic surface
// (the surface block: uSurfaceKind, uSurfaceParams, uPatchPoints) for the normal at the
// interpolated object-space point, or the teapot patch at the interpolated (u, v).
// The vertex shader sets up the normal and the eye-coordinate position; the fragment
// shader lights each fragment.

out vec3 vNormal;
out vec3 vECpos;
out vec3 vMCposition;
out vec2 vST;
flat out uint vPatch;
out vec2 vTexCoord;

#include "lib/normalize.glsl"

void main( )
{
    vNormal = normalizeOrZero( uNormalMatrix * aNormal );
    vECpos = ( uModelViewMatrix * aVertex ).xyz;
    vMCposition = aVertex.xyz;
    vST = aTexCoord0.st;
    vPatch = aPatch;
    vTexCoord = aTexCoord0.st;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
