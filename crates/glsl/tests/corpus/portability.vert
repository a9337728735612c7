#version 300 es
#ifdef GL_ES
precision highp float;
#endif
#pragma optimize(on)
// Shaders written for WebGL / GLSL ES and other drivers: a prototype before
// main and the definition after it, invariant, an early return (the depth
// remap still runs), aTexCoord0 declared as a vec2, a uniform with a default.
uniform float uScale = 1.;
in vec2 aTexCoord0;
out vec2 vST;
invariant gl_Position;

vec3 warp( vec3 p );

void main()
{
    vST = aTexCoord0;
    gl_Position = uModelViewProjectionMatrix * vec4( warp( aVertex.xyz ), 1. );
    gl_PointSize = 2.;
    if( uScale > 0. )
        return;
    gl_Position = vec4( 0. );
}

vec3 warp( vec3 p )
{
    return p * uScale;
}
