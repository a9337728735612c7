#version 330 compatibility
// The image on unit uTexUnit, as a course shader samples it.
uniform sampler2D uTexUnit;
in vec2 vST;
void main()
{
	gl_FragColor = texture2D(uTexUnit, vST);
}
