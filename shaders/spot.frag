#version 330 compatibility
// The chapter's spot light (Figure 6.2): ambient always, diffuse from the interpolated
// vLightIntensity times the spot factor at this fragment; no specular unless the Program line
// sets uKs ("we omit the specular contribution in this case").

in float vLightIntensity;
in float vBackLightIntensity;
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
    float intensity = gl_FrontFacing ? vLightIntensity : vBackLightIntensity;
    fFragColor = ( ADSLightModel( vECpos, vNormal, vec3( 0. ), gl_FrontFacing, intensity ) ) * texture( uTexUnit, vTexCoord );
}
