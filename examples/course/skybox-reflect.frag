#version 330 compatibility
// skybox-reflect.frag
// Mix a plain grey with what the cube map shows along the reflection.

uniform samplerCube uCubeUnit;	// texture unit 6: the cube map beside the walls' 2D images
uniform float uMirror;		// 0: plain grey, 1: a perfect mirror

in vec3 vR;
in float vLight;

void
main( )
{
	vec3 mirrored = texture( uCubeUnit, normalize( vR ) ).rgb;
	vec3 plain = vec3( .6 ) * vLight;
	gl_FragColor = vec4( mix( plain, mirrored, uMirror ), 1. );
}
