#version 330 compatibility
// Spot and fuzzy spot lights
// The chapter's Figure 6.2 and exercise 4: Phong shading whose lights may be spots, hard or fuzzy
// (uLightSource[i].spotEdgeWidth > 0: the smoothstep edge).
// The vertex shader sets up the normal and the eye-coordinate position; the fragment
// shader lights each fragment.

out vec3 vNormal;
out vec3 vECpos;
out vec2 vTexCoord;

// glam's normalize_or_zero: v / |v|, or 0 where 1/|v| is not a positive finite number.
vec3 normalizeOrZero( vec3 v )
{
    float rcp = 1. / length( v );
    return ( rcp > 0. && rcp < 3.402823e38 ) ? v * rcp : vec3( 0. );
}

void main( )
{
    vNormal = normalizeOrZero( uNormalMatrix * aNormal );
    vECpos = ( uModelViewMatrix * aVertex ).xyz;
    vTexCoord = aTexCoord0.st;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
