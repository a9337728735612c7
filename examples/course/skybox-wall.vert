#version 330 compatibility
// skybox-wall.vert
// A wall of the room: its texture coordinates, nothing lit.

out vec2 vST;

void
main( )
{
	vST = gl_MultiTexCoord0.st;
	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
