#version 110
// GLSL 1.10: attribute and varying, the book's aliases declared by the user.
attribute vec4 aVertex;
attribute vec3 aNormal;
varying vec3 vN;
uniform mat4 uModelViewProjectionMatrix;

void main()
{
    vN = aNormal;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
