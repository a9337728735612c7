#version 330 compatibility
// skybox-wall.frag
// The wall's own image: whatever `Texture2D 6 ...` stood before it.

uniform sampler2D uTexUnit;	// texture unit 6 (see the GLIB file)

in vec2 vST;

void
main( )
{
	gl_FragColor = vec4( texture( uTexUnit, vST ).rgb, 1. );
}
