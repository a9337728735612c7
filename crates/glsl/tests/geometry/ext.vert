#version 120
// Written for shadelab's tests: a pair from the EXT_geometry_shader4 days.
varying vec3 vNormal;

void main()
{
    vNormal = normalize(gl_NormalMatrix * gl_Normal);
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
