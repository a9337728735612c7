#version 330 compatibility
// Wireframe (glman's WireTeapot): each triangle is drawn whole with its barycentric
// coordinates (aBarycentric: (1,0,0), (0,1,0), (0,0,1) at the corners of the de-indexed
// mesh), interpolated without perspective; the fragment shader keeps fragments within
// half a line width of an edge. The colour is lit per vertex, front side.

noperspective out vec3 vBarycentric;
out vec4 vColor;

#include "lib/ads.glsl"

void main( )
{
    vec3 ECpos = ( uModelViewMatrix * aVertex ).xyz;
    vec3 transNorm = normalizeOrZero( uNormalMatrix * aNormal );
    vColor = ADSLightModel( ECpos, transNorm, vec3( 0. ), true, -1. );
    vBarycentric = aBarycentric;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
