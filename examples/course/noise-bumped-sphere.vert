#version 330 compatibility
// noise-bumped-sphere.vert
// Per-fragment lighting setup: pass the eye-space normal N, the vector to the
// light L and the vector to the eye E, plus the model-coordinate position
// (the noise is looked up there, so the bumps stick to the object).

out vec3 vMCposition;	// model coordinates, for the noise lookup
out vec3 vN;		// normal vector, eye space
out vec3 vL;		// vector from point to light, eye space
out vec3 vE;		// vector from point to eye, eye space

const vec3 LIGHTPOSITION = vec3( 5., 5., 5. );	// eye coordinates

void
main( )
{
	vMCposition = gl_Vertex.xyz;

	vec4 ECposition = gl_ModelViewMatrix * gl_Vertex;
	vN = normalize( gl_NormalMatrix * gl_Normal );
	vL = LIGHTPOSITION - ECposition.xyz;
	vE = vec3( 0., 0., 0. ) - ECposition.xyz;	// the eye is at the origin

	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
