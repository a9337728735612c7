#version 330 compatibility
// Flat shading: applies the colour the vertex shader computed (the front or the back one).

flat in vec4 vColor;
flat in vec4 vBackColor;
out vec4 fFragColor;

void main( )
{
    fFragColor = gl_FrontFacing ? vColor : vBackColor;
}
