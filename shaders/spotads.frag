#version 330 compatibility
// Spot and fuzzy spot lights with the whole ADS function at each fragment (exercise 4).

in vec3 vNormal;
in vec3 vECpos;
in vec2 vTexCoord;
// GL_MODULATE texturing (OpenGL 2.1 §3.13, Table 3.22): the colour times the texel of the
// Program line's uTexUnit at the shape's texture coordinates; a white texel when none.
uniform sampler2D uTexUnit;
out vec4 fFragColor;

#include "lib/ads.glsl"

void main( )
{
    fFragColor = ( ADSLightModel( vECpos, vNormal, vec3( 0. ), gl_FrontFacing, -1. ) ) * texture( uTexUnit, vTexCoord );
}
