#version 330 compatibility
// One slice of glman's Noise3, texel by texel (level 0), and Noise2;
// opaque (glman blends), the alpha channel shown as grey with uAlpha.
uniform sampler3D Noise3;
uniform sampler2D Noise2;
uniform float uSize;
uniform bool uTwo;
uniform bool uAlpha;
in vec2 vST;
void main()
{
	vec2 st = (floor(vST * uSize) + .5) / uSize;
	vec4 n;
	if (uTwo)
		n = textureLod(Noise2, st, 0.);
	else
		n = textureLod(Noise3, vec3(st, (5. + .5) / uSize), 0.);
	gl_FragColor = uAlpha ? vec4(n.aaa, 1.) : vec4(n.rgb, 1.);
}
