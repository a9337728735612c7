#version 330 compatibility
// timer-pattern.vert
// Per-fragment lighting setup; the torus's texture coordinates go on to the
// fragment shader, which makes the pattern out of them.

out vec2 vST;		// s around the ring, t around the tube (both 0. to 1.)
out vec3 vN;		// normal vector, eye space
out vec3 vL;		// vector from point to light, eye space
out vec3 vE;		// vector from point to eye, eye space

const vec3 LIGHTPOSITION = vec3( 3., 5., 6. );	// eye coordinates

void
main( )
{
	vST = gl_MultiTexCoord0.st;

	vec4 ECposition = gl_ModelViewMatrix * gl_Vertex;
	vN = normalize( gl_NormalMatrix * gl_Normal );
	vL = LIGHTPOSITION - ECposition.xyz;
	vE = vec3( 0., 0., 0. ) - ECposition.xyz;

	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
