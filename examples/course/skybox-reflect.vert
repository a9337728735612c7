#version 330 compatibility
// skybox-reflect.vert
// The reflection vector, in eye space. The GLIB file's LookAt only moves
// the eye back along +z, so eye-space directions are the room's directions.

out vec3 vR;		// reflected view direction
out float vLight;	// a little diffuse shading for the plain look

void
main( )
{
	vec3 ECposition = vec3( gl_ModelViewMatrix * gl_Vertex );
	vec3 N = normalize( gl_NormalMatrix * gl_Normal );
	vec3 E = normalize( ECposition );	// from the eye to the point
	vR = reflect( E, N );
	vLight = .3 + .7 * max( dot( N, normalize( vec3( 1., 1., 1. ) ) ), 0. );
	gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
