#version 330 compatibility
in vec3 vNormal;
uniform sampler2D uTexUnit;
out vec4 fFragColor;
vec4 lookup( sampler2D s, vec2 st ) { return texture( s, st ); }
void main()
{
    fFragColor = lookup( uTexUnit, vNormal.xy );
}
