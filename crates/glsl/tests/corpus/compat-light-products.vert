#version 120
// The classic per-pixel lighting of fixed-function ports: OpenGL's derived
// light and light-model products instead of material × light by hand.
varying vec3 vNormal;
varying vec3 vECpos;
void main()
{
    vNormal = gl_NormalMatrix * gl_Normal;
    vECpos = ( gl_ModelViewMatrix * gl_Vertex ).xyz;
    gl_Position = ftransform();
}
