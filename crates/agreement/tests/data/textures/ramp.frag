#version 330 compatibility
// A raw 1D texture (glman's Texture1D) across the quad.
uniform sampler1D uRamp;
in vec2 vST;
void main()
{
	gl_FragColor = texture1D(uRamp, vST.s);
}
