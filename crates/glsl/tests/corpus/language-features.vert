#version 400
// Language features course shaders use: several declarations on a line, structs,
// const arrays, functions with in/out/inout parameters, #define (object- and
// function-like), int, bool and matrix uniforms, flat int varyings, precision.
#define TWO_PI 6.28318530718
#define SQUARE(x) ((x) * (x))

precision highp float;

struct Wave
{
    float amplitude;
    float frequency;
};

uniform float uTime, uAmp, uFreq;
uniform int uCount;
uniform mat4 uWarp;
uniform mat4 uModelViewMatrix;      // glman's built-in, declared: the declaration is dropped
uniform mat3 uNormalMatrix;

const vec3 PALETTE[3] = vec3[3]( vec3( 1., 0., 0. ), vec3( 0., 1., 0. ), vec3( 0., 0., 1. ) );
const float WEIGHTS[4] = float[4]( 0.1, 0.2, 0.3, 0.4 );

out vec3 vColor, vMCposition;
flat out int vIndex;
noperspective out vec2 vScreen;

float height( in Wave w, in float x, out float slope )
{
    float phase = TWO_PI * w.frequency * x;
    slope = w.amplitude * TWO_PI * w.frequency * cos( phase );
    return w.amplitude * sin( phase );
}

void accumulate( inout vec3 sum, in vec3 value )
{
    sum += value;
}

void main()
{
    Wave w = Wave( uAmp, uFreq );
    float slope;
    vec4 v = aVertex;
    v.y += height( w, v.x + uTime, slope );
    vec3 sum = vec3( 0. );
    for( int i = 0; i < 3; i++ )
        accumulate( sum, PALETTE[i] * WEIGHTS[i] );
    vIndex = uCount % 3;
    vColor = sum + vec3( SQUARE( slope ) );
    vMCposition = v.xyz;
    vec4 clip = uModelViewProjectionMatrix * uWarp * v;
    vScreen = clip.xy / clip.w;
    gl_Position = clip;
}
