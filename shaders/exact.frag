#version 330 compatibility
// Exact shading: the ADS lighting model at each fragment.

in vec3 vNormal;
in vec3 vECpos;
in vec3 vMCposition;
in vec2 vST;
flat in uint vPatch;
in vec2 vTexCoord;
// GL_MODULATE texturing (OpenGL 2.1 §3.13, Table 3.22): the colour times the texel of the
// Program line's uTexUnit at the shape's texture coordinates; a white texel when none.
uniform sampler2D uTexUnit;
out vec4 fFragColor;

#include "lib/ads.glsl"

// ---- exact normals: shadelab_geometry::Surface::normal_at, line for line ----
// glam's normalize_or: v / |v|, or the fallback where 1/|v| is not a positive finite number.
vec3 normalizeOr( vec3 v, vec3 fallback )
{
    float rcp = 1. / length( v );
    return ( rcp > 0. && rcp < 3.402823e38 ) ? v * rcp : fallback;
}

// Rust's signum (+0 gives +1).
float signOf( float x )
{
    return x >= 0. ? 1. : -1.;
}

vec3 torusNormal( vec3 p, float major )
{
    vec3 radial = normalizeOr( vec3( p.x, p.y, 0. ), vec3( 1., 0., 0. ) );
    return normalizeOr( p - radial * abs( major ), radial );
}

vec3 cuboidNormal( vec3 p, vec3 halfExtents )
{
    vec3 h = max( abs( halfExtents ), vec3( 1.175494e-38 ) );
    vec3 q = p / h;
    vec3 a = abs( q );
    if( a.x >= a.y && a.x >= a.z )
        return vec3( signOf( q.x ), 0., 0. );
    else if( a.y >= a.z )
        return vec3( 0., signOf( q.y ), 0. );
    return vec3( 0., 0., signOf( q.z ) );
}

vec3 cylinderNormal( vec3 p, float radius, float len )
{
    radius = abs( radius );
    len = abs( len );
    float rho = length( p.xy );
    float side = abs( rho - radius );
    float bottom = abs( p.z );
    float top = abs( p.z - len );
    if( side <= bottom && side <= top )
        return normalizeOr( vec3( p.x, p.y, 0. ), vec3( 1., 0., 0. ) );
    else if( bottom <= top )
        return vec3( 0., 0., -1. );
    return vec3( 0., 0., 1. );
}

vec3 coneNormal( vec3 p, float radius, float height )
{
    float r = abs( radius );
    float h = abs( height );
    float rho = length( p.xy );
    float slant = length( vec2( r, h ) );
    // distance to the side line from (r, 0) to (0, h) in the (rho, z) plane
    float side = slant > 0. ? abs( ( h * rho + r * p.z - r * h ) / slant ) : 3.402823e38;
    if( abs( p.z ) < side )
        return vec3( 0., 0., -1. );
    vec3 radial = normalizeOr( vec3( p.x, p.y, 0. ), vec3( 1., 0., 0. ) );
    return normalizeOr( radial * h + vec3( 0., 0., 1. ) * r, vec3( 0., 0., 1. ) );
}

// The teapot: cubic Bezier patches, control points in uPatchPoints (Newell's Z-up frame).
vec4 bernstein( float t )
{
    float s = 1. - t;
    return vec4( s * s * s, 3. * ( s * s ) * t, 3. * ( t * t ) * s, t * t * t );
}

vec4 bernsteinSlope( float t )
{
    float s = 1. - t;
    return vec4( -( 3. * ( s * s ) ), 3. * s * ( s - 2. * t ), -( 3. * t * ( t - 2. * s ) ), 3. * ( t * t ) );
}

// sum w_i P_i, summed symmetrically as the CPU does
vec3 combine( vec4 w, vec3 p0, vec3 p1, vec3 p2, vec3 p3 )
{
    return ( p0 * w.x + p3 * w.w ) + ( p1 * w.y + p2 * w.z );
}

vec3 patchPoint( int patchIndex, int k )
{
    return uPatchPoints[16 * patchIndex + k].xyz;
}

bool samePoints( int patchIndex, int a, int b, int c, int d )
{
    vec3 p = patchPoint( patchIndex, a );
    return patchPoint( patchIndex, b ) == p && patchPoint( patchIndex, c ) == p && patchPoint( patchIndex, d ) == p;
}

// dP/du x dP/dv at (u, v), or its limit along an edge where one factor vanishes.
vec3 patchRawNormal( int patchIndex, float u, float v )
{
    vec4 bu = bernstein( u );
    vec4 du = bernsteinSlope( u );
    vec4 bv = bernstein( v );
    vec4 dv = bernsteinSlope( v );
    vec3 r[4];
    vec3 dr[4];
    for( int j = 0; j < 4; j++ )
    {
        bool collapsed = ( j == 0 && samePoints( patchIndex, 0, 1, 2, 3 ) ) || ( j == 3 && samePoints( patchIndex, 12, 13, 14, 15 ) );
        vec3 p0 = patchPoint( patchIndex, 4 * j );
        vec3 p1 = patchPoint( patchIndex, 4 * j + 1 );
        vec3 p2 = patchPoint( patchIndex, 4 * j + 2 );
        vec3 p3 = patchPoint( patchIndex, 4 * j + 3 );
        r[j] = collapsed ? p0 : combine( bu, p0, p1, p2, p3 );
        dr[j] = collapsed ? vec3( 0. ) : combine( du, p0, p1, p2, p3 );
    }
    vec3 pu = combine( bv, dr[0], dr[1], dr[2], dr[3] );
    vec3 pv = combine( dv, r[0], r[1], r[2], r[3] );
    vec3 puv = combine( dv, dr[0], dr[1], dr[2], dr[3] );
    if( ( u == 0. && samePoints( patchIndex, 0, 4, 8, 12 ) ) || ( u == 1. && samePoints( patchIndex, 3, 7, 11, 15 ) ) )
        pv = vec3( 0. );
    vec3 n = cross( pu, pv );
    if( dot( n, n ) > 1e-12 )
        return n;
    vec3 alongRow = cross( puv, pv ) * ( v < 0.5 ? 1. : -1. );
    vec3 alongColumn = cross( pu, puv ) * ( u < 0.5 ? 1. : -1. );
    return dot( alongRow, alongRow ) >= dot( alongColumn, alongColumn ) ? alongRow : alongColumn;
}

vec3 patchNormal( int patchIndex, vec2 uv )
{
    if( patchIndex < 0 || patchIndex >= 32 )
        return vec3( 0., 1., 0. );
    float u = clamp( uv.x, 0., 1. );
    float v = clamp( uv.y, 0., 1. );
    float orientation = uPatchPoints[16 * patchIndex].w < 0. ? -1. : 1.;
    vec3 n = patchRawNormal( patchIndex, u, v );
    if( dot( n, n ) <= 1e-12 )
    {
        // last resort: a nearby interior point
        float u2 = u + ( 0.5 - u ) * 1e-3;
        float v2 = v + ( 0.5 - v ) * 1e-3;
        n = normalizeOr( patchRawNormal( patchIndex, u2, v2 ) * orientation, vec3( 0., 0., 1. ) );
    }
    else
    {
        n = normalize( n * orientation );
    }
    return vec3( n.x, n.z, -n.y ); // Newell's Z-up frame to the mesh's Y-up frame
}

// The exact unit outward normal in object space (uSurfaceKind.x: 1 sphere, 2 torus,
// 3 plane, 4 cuboid, 5 cylinder, 6 cone, 7 teapot).
vec3 surfaceNormal( vec3 p, vec2 uv, int patchIndex )
{
    int kind = uSurfaceKind.x;
    vec4 k = uSurfaceParams;
    vec3 n;
    if( kind == 1 )
        n = normalizeOr( p, vec3( 0., 1., 0. ) );
    else if( kind == 2 )
        n = torusNormal( p, k.x );
    else if( kind == 3 )
        n = normalizeOr( k.xyz, vec3( 0., 0., 1. ) );
    else if( kind == 4 )
        n = cuboidNormal( p, k.xyz );
    else if( kind == 5 )
        n = cylinderNormal( p, k.x, k.y );
    else if( kind == 6 )
        n = coneNormal( p, k.x, k.y );
    else
        n = patchNormal( patchIndex, uv );
    return n;
}
// ---- end of exact normals ----

void main( )
{
    vec3 normal = uSurfaceKind.x == 0 ? vNormal : uNormalMatrix * surfaceNormal( vMCposition, vST, int( vPatch ) );
    fFragColor = ( ADSLightModel( vECpos, normal, vec3( 0. ), gl_FrontFacing, -1. ) ) * texture( uTexUnit, vTexCoord );
}
