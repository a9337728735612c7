#version 150 core
uniform sampler3D uNoise;
uniform samplerCube uEnvironment;
in vec3 vLight;
in vec3 vObjectEye;
flat in int vVertex;
out vec4 fFragColor;

void main()
{
    vec4 noise = texture3D( uNoise, vObjectEye );
    vec4 env = textureCube( uEnvironment, normalize( vObjectEye ) );
    fFragColor = vec4( vLight, 1. ) * noise * env + float( vVertex % 2 ) * 0.01;
}
