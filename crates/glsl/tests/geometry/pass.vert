#version 330 compatibility
// Written for shadelab's tests: lights nothing, passes the eye-space
// normal and position on to the geometry shader.
out vec3 vNormal;
out vec3 vECpos;

void main()
{
    vNormal = normalize(gl_NormalMatrix * gl_Normal);
    vECpos = (gl_ModelViewMatrix * gl_Vertex).xyz;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
