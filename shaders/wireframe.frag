#version 330 compatibility
// Wireframe: the distance in pixels to edge k is b_k / |grad b_k| (b_k is affine in window
// space, 0 on edge k, so its gradient's length is 1 / the corner's height over the edge:
// the same distance the CPU program computes from the window-space corners).

noperspective in vec3 vBarycentric;
in vec4 vColor;
out vec4 fFragColor;

const float LINE_WIDTH = 1.;

void main( )
{
    vec3 dx = dFdx( vBarycentric );
    vec3 dy = dFdy( vBarycentric );
    vec3 gradient = sqrt( dx * dx + dy * dy );
    vec3 distance = vBarycentric / max( gradient, vec3( 1e-30 ) );
    if( min( distance.x, min( distance.y, distance.z ) ) > 0.5 * LINE_WIDTH )
        discard;
    fFragColor = vColor;
}
