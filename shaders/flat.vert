#version 330 compatibility
// Flat shading
// The chapter's Figure 6.3: lit per vertex, `flat out`, so each triangle takes its provoking vertex's colour.
// Per-vertex lighting: the vertex shader lights the vertex (front and back colours for
// two-sided lighting), the rasterizer does not interpolate (flat: the provoking vertex's colour),
// the fragment shader applies it (crates/raster: programs::PerVertex).

flat out vec4 vColor;
flat out vec4 vBackColor;
flat out vec4 vSecondaryColor;     // the specular sum under separate specular, else black
flat out vec4 vBackSecondaryColor;
out vec2 vTexCoord;

#include "lib/ads.glsl"

void main( )
{
    vec3 ECpos = ( uModelViewMatrix * aVertex ).xyz;
    vec3 transNorm = normalizeOrZero( uNormalMatrix * aNormal );
    vColor = ADSLightModelSeparate( ECpos, transNorm, vec3( 0. ), true, -1., vSecondaryColor );
    vBackColor = vColor;
    vBackSecondaryColor = vSecondaryColor;
    if( uTwoSided != 0 )
        vBackColor = ADSLightModelSeparate( ECpos, transNorm, vec3( 0. ), false, -1., vBackSecondaryColor );
    vTexCoord = aTexCoord0.st;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
