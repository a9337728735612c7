#version 330 compatibility
// Per-fragment ADS, course style: the light is a constant, vN vL vE in eye space.
out vec3 vMCposition;
out vec3 vN;
out vec3 vL;
out vec3 vE;

const vec3 LIGHTPOSITION = vec3(5., 5., 10.);

void main()
{
	vMCposition = gl_Vertex.xyz;
	vec4 ECposition = gl_ModelViewMatrix * gl_Vertex;
	vN = normalize(gl_NormalMatrix * gl_Normal);
	vL = LIGHTPOSITION - ECposition.xyz;
	vE = vec3(0., 0., 0.) - ECposition.xyz;
	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
