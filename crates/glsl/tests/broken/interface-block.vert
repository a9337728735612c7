#version 330 compatibility
uniform Lights
{
    vec4 position;
};
out vec3 vNormal;
void main()
{
    vNormal = aNormal;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
