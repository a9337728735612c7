#version 330 compatibility
// two-pass-toon.vert -- the window-filling quad of the second pass.

out vec2 vST;

void
main( )
{
	vST = gl_MultiTexCoord0.st;
	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
