#version 120
// GLSL 1.20 with OpenGL's compatibility state: attribute-free built-ins,
// varying, ftransform(), gl_FrontColor and gl_TexCoord[0].
varying vec3 vNormal;
varying vec3 vLightDir;

void main()
{
    vNormal = normalize( gl_NormalMatrix * gl_Normal );
    vec4 ECposition = gl_ModelViewMatrix * gl_Vertex;
    vLightDir = gl_LightSource[0].position.xyz - ECposition.xyz * gl_LightSource[0].position.w;
    gl_FrontColor = gl_Color;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
