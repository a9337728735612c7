#version 330 compatibility
// two-pass-scene.vert -- per-fragment lighting setup for the first pass.

out vec3 vN;	// normal, eye space
out vec3 vL;	// point to light, eye space
out vec3 vE;	// point to eye, eye space

const vec3 LIGHTPOSITION = vec3( 4., 5., 6. );	// eye coordinates

void
main( )
{
	vec4 ECposition = gl_ModelViewMatrix * gl_Vertex;
	vN = normalize( gl_NormalMatrix * gl_Normal );
	vL = LIGHTPOSITION - ECposition.xyz;
	vE = -ECposition.xyz;
	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
