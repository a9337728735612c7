#version 400
uniform float uTime;
uniform highp vec3 uTint;
uniform ivec2 uGrid;
in vec3 vColor;
in vec3 vMCposition;
flat in int vIndex;
noperspective in vec2 vScreen;
out vec4 fFragColor;

void main()
{
    vec3 c = vColor * uTint;
    if( vIndex == 1 && ( int( vMCposition.x * float( uGrid.x ) ) % 2 ) == 0 )
        c *= 0.5;
    fFragColor = vec4( c, 1. ) + 0.01 * vec4( vScreen, sin( uTime ), 0. );
}
