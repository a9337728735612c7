#version 330 compatibility
// Smooth (Gouraud) shading: applies the colour the vertex shader computed (the front or the back one).

in vec4 vColor;
in vec4 vBackColor;
in vec2 vTexCoord;
// GL_MODULATE texturing (OpenGL 2.1 §3.13, Table 3.22): the colour times the texel of the
// Program line's uTexUnit at the shape's texture coordinates; a white texel when none.
uniform sampler2D uTexUnit;
out vec4 fFragColor;

void main( )
{
    fFragColor = ( gl_FrontFacing ? vColor : vBackColor ) * texture( uTexUnit, vTexCoord );
}
