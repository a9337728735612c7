#version 330 compatibility
// Fixed-function OpenGL lighting
// OpenGL 2.1 section 2.14.1 per vertex (half-angle specular, ambient attenuated: the rules the state gives).
// Per-vertex lighting: the vertex shader lights the vertex (front and back colours for
// two-sided lighting), the rasterizer interpolates the colour,
// the fragment shader applies it (crates/raster: programs::PerVertex).

out vec4 vColor;
out vec4 vBackColor;
out vec4 vSecondaryColor;     // the specular sum under separate specular, else black
out vec4 vBackSecondaryColor;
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
