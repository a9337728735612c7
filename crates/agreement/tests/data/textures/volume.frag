#version 330 compatibility
// One slice of a raw 3D texture (glman's Texture3D), level 0.
uniform sampler3D uVolume;
uniform float uSlice;
in vec2 vST;
void main()
{
	gl_FragColor = textureLod(uVolume, vec3(vST, uSlice), 0.);
}
