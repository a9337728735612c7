#version 330 compatibility
// A cube map (glman's CubeMap) looked up along uDir.
uniform samplerCube uCube;
uniform vec3 uDir;
void main()
{
	gl_FragColor = textureCube(uCube, uDir);
}
