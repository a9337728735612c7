#version 330 compatibility
// textured-obj.vert
// Per-fragment lighting setup, plus the OBJ's texture coordinates.

out vec2 vST;		// texture coordinates (the OBJ's vt)
out vec3 vN;		// normal vector, eye space
out vec3 vL;		// vector from point to light, eye space
out vec3 vE;		// vector from point to eye, eye space

uniform float uLightX, uLightY, uLightZ;	// the light, in eye coordinates

void
main( )
{
	vST = gl_MultiTexCoord0.st;

	vec4 ECposition = gl_ModelViewMatrix * gl_Vertex;
	vN = normalize( gl_NormalMatrix * gl_Normal );
	vL = vec3( uLightX, uLightY, uLightZ ) - ECposition.xyz;
	vE = vec3( 0., 0., 0. ) - ECposition.xyz;

	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
