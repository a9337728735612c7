#version 330 compatibility
// The image on unit uTexUnit, repeated uTiles times each way (GL_REPEAT).
uniform sampler2D uTexUnit;
uniform float uTiles;
in vec2 vST;
void main()
{
	gl_FragColor = texture(uTexUnit, vST * uTiles);
}
