#version 330 compatibility
// One slice of glman's Noise3, texel by texel (level 0), and Noise2.
uniform sampler3D Noise3;
uniform sampler2D Noise2;
uniform float uSize;
uniform bool uTwo;
in vec2 vST;
void main()
{
	vec2 st = (floor(vST * uSize) + .5) / uSize;
	if (uTwo)
		gl_FragColor = textureLod(Noise2, st, 0.);
	else
		gl_FragColor = textureLod(Noise3, vec3(st, (5. + .5) / uSize), 0.);
}
