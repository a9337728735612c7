#version 330 compatibility
// Passes the texture coordinates on (glman's gl_MultiTexCoord0).
out vec2 vST;
void main()
{
	vST = gl_MultiTexCoord0.st;
	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
