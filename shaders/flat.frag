#version 330 compatibility
// Flat shading: applies the colour the vertex shader computed (the front or the back one).

flat in vec4 vColor;
flat in vec4 vBackColor;
flat in vec4 vSecondaryColor;
flat in vec4 vBackSecondaryColor;
in vec2 vTexCoord;
// GL_MODULATE texturing (OpenGL 2.1 §3.13, Table 3.22): the colour times the texel of the
// Program line's uTexUnit at the shape's texture coordinates; a white texel when none.
uniform sampler2D uTexUnit;
out vec4 fFragColor;

void main( )
{
    // OpenGL's colour sum (OpenGL 2.1 section 3.11): the secondary colour (separate specular)
    // is added after texturing.
    vec4 primary = ( gl_FrontFacing ? vColor : vBackColor ) * texture( uTexUnit, vTexCoord );
    vec4 secondary = gl_FrontFacing ? vSecondaryColor : vBackSecondaryColor;
    fFragColor = uSeparateSpecular != 0 ? clamp( primary + secondary, 0., 1. ) : primary;
}
