#version 330 compatibility
// glman's Timer as the red channel.
uniform float Timer;
void main()
{
	gl_FragColor = vec4(Timer, 0., 1. - Timer, 1.);
}
