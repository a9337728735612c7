#version 330 compatibility
// Written for shadelab's tests: pass.vert writing pass.geom's outputs
// itself, so that pass.frag can be drawn without a geometry shader.
out vec3 gNormal;
out vec3 gECpos;

void main()
{
    gNormal = normalize(gl_NormalMatrix * gl_Normal);
    gECpos = (gl_ModelViewMatrix * gl_Vertex).xyz;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
