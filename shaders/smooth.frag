#version 330 compatibility
// Smooth (Gouraud) shading: applies the colour the vertex shader computed (the front or the back one).

in vec4 vColor;
in vec4 vBackColor;
out vec4 fFragColor;

void main( )
{
    fFragColor = gl_FrontFacing ? vColor : vBackColor;
}
