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

// ---- ADS lighting: shadelab_light, line for line (keep every copy identical) ----
// Symbols (the chapter's Figure 6.1), all unit vectors in eye coordinates:
//   N normal, L point -> light, E point -> eye, R = 2(N.L)N - L, H = normalize(L + E),
//   T tangent (brush direction), SH shininess.
// c = e_m + a_m*a_scene + sum_i att_i*spot_i*(a_m*a_i [OpenGL rule only scaled] + d_m*d_i*max(N.L,0)
//     + s_m*s_i*f_i*S^SH), clamped to [0,1]  (OpenGL 2.1 eq. 2.1; the chapter's A + D + S).
// The rules come from the state: uSpecularRule (0 R.E, 1 N.H, 2 anisotropic along T,
// 3 along N x T) and uAmbientRule (0 OpenGL, 1 the book's "attenuation does not act on
// the ambient light component").

// glam's normalize_or_zero: v / |v|, or 0 where 1/|v| is not a positive finite number.
vec3 normalizeOrZero( vec3 v )
{
    float rcp = 1. / length( v );
    return ( rcp > 0. && rcp < 3.402823e38 ) ? v * rcp : vec3( 0. );
}

// A = L_A * M_A
vec3 ambientTerm( vec3 light, vec3 material )
{
    return light * material;
}

// max(N.L, 0)
float lambert( vec3 N, vec3 L )
{
    return max( dot( N, L ), 0. );
}

// D = L_D * M_D * max(N.L, 0)
vec3 diffuseTerm( vec3 light, vec3 material, float lambertCosine )
{
    return light * material * lambertCosine;
}

// R = 2(N.L)N - L  (GLSL's reflect(-L, N))
vec3 reflection( vec3 N, vec3 L )
{
    return 2. * dot( N, L ) * N - L;
}

// H = normalize(L + E)
vec3 halfAngle( vec3 L, vec3 E )
{
    return normalizeOrZero( L + E );
}

// The chapter's anisotropic cosine (Figure 6.7): dl*de + sqrt(1-dl*dl)*sqrt(1-de*de).
float anisotropicCosine( vec3 T, vec3 L, vec3 E )
{
    float dl = dot( T, L );
    float de = dot( T, E );
    return dl * de + sqrt( max( 1. - dl * dl, 0. ) ) * sqrt( max( 1. - de * de, 0. ) );
}

// max(cosine, 0)^SH, with x^0 = 1 (OpenGL 2.1).
float specularPower( float cosine, float shininess )
{
    return shininess == 0. ? 1. : pow( max( cosine, 0. ), shininess );
}

// S = L_S * M_S * power where N.L > 0 (OpenGL's f_i), else 0.
vec3 specularTerm( vec3 light, vec3 material, float NdotL, float power )
{
    return NdotL > 0. ? light * material * power : vec3( 0. );
}

// 1 / (k_c + k_l d + k_q d^2); 0 where the denominator is not positive and finite.
float attenuation( int i, float d )
{
    float denominator = uLightSource[i].constantAttenuation + uLightSource[i].linearAttenuation * d
                      + uLightSource[i].quadraticAttenuation * d * d;
    return ( denominator > 0. && denominator < 3.402823e38 ) ? 1. / denominator : 0.;
}

// The spot factor: 1 without a spot (cutoff 180); max(cos,0)^exponent inside a hard
// cone; the chapter's fuzzy spot: smoothstep between the cosines of cutoff +- width/2.
float spotFactor( int i, float cosine )
{
    if( uLightSource[i].spotCutoff == 180. )
        return 1.;
    float exponent = uLightSource[i].spotExponent;
    float falloff = exponent == 0. ? 1. : pow( max( cosine, 0. ), exponent );
    float width = uLightSource[i].spotEdgeWidth;
    if( width > 0. )
    {
        float cutoff = uLightSource[i].spotCutoff;
        float outer = cos( radians( clamp( cutoff + 0.5 * width, 0., 180. ) ) );
        float inner = cos( radians( clamp( cutoff - 0.5 * width, 0., 180. ) ) );
        return falloff * smoothstep( outer, inner, cosine );
    }
    return cosine >= uLightSource[i].spotCosCutoff ? falloff : 0.;
}

// One light's ambient + diffuse + specular at eye-space point V (shadelab_light::light_terms).
vec3 lightTerms( vec3 V, vec3 N, vec3 E, vec3 T, int i, vec3 Ma, vec3 Md, vec3 Ms, float SH )
{
    vec4 P = uLightSource[i].position;
    vec3 L;
    bool positional = P.w != 0.;
    float d = 0.;
    if( !positional )
    {
        L = normalizeOrZero( P.xyz );
    }
    else
    {
        vec3 toLight = P.xyz / P.w - V;
        d = length( toLight );
        L = ( d > 0. && d < 3.402823e38 ) ? toLight / d : vec3( 0. );
    }
    bool noAttenuation = uLightSource[i].constantAttenuation == 1. && uLightSource[i].linearAttenuation == 0.
                      && uLightSource[i].quadraticAttenuation == 0.;
    float att = ( positional && !noAttenuation ) ? attenuation( i, d ) : 1.;
    bool isSpot = uLightSource[i].spotCutoff != 180.;
    float spotCosine = isSpot ? dot( -L, normalizeOrZero( uLightSource[i].spotDirection ) ) : 1.;
    float spot = spotFactor( i, spotCosine );
    float scale = att * spot;

    float NdotL = dot( N, L );
    float cosine;
    if( uSpecularRule == 0 )
    {
        vec3 R = reflection( N, L );
        cosine = dot( R, E );
    }
    else if( uSpecularRule == 1 )
    {
        vec3 H = halfAngle( L, E );
        cosine = dot( N, H );
    }
    else
    {
        vec3 B = uSpecularRule == 2 ? T : normalizeOrZero( cross( N, T ) );
        cosine = B == vec3( 0. ) ? 0. : anisotropicCosine( B, L, E );
    }
    float power = specularPower( cosine, SH );

    vec3 ambient = ambientTerm( uLightSource[i].ambient.xyz, Ma );
    if( uAmbientRule == 0 )
        ambient = ambient * scale;
    vec3 diffuse = diffuseTerm( uLightSource[i].diffuse.xyz, Md, lambert( N, L ) ) * scale;
    vec3 specular = specularTerm( uLightSource[i].specular.xyz, Ms, NdotL, power ) * scale;
    return ambient + diffuse + specular;
}

// The lit colour at eye-space point V with normal N and tangent T (shadelab_light::shade),
// on the front or the back: two-sided lighting lights back faces with -N and the back
// material (OpenGL 2.1 section 2.14.1).
vec4 ADSLightModel( vec3 V, vec3 N, vec3 T, bool front )
{
    bool back = uTwoSided != 0 && !front;
    if( back )
        N = -N;
    vec4 Me = back ? uBackMaterial.emission : uFrontMaterial.emission;
    vec4 Ma = back ? uBackMaterial.ambient : uFrontMaterial.ambient;
    vec4 Md = back ? uBackMaterial.diffuse : uFrontMaterial.diffuse;
    vec4 Ms = back ? uBackMaterial.specular : uFrontMaterial.specular;
    float SH = back ? uBackMaterial.shininess : uFrontMaterial.shininess;

    T = uSpecularRule >= 2 ? normalizeOrZero( T ) : vec3( 0. );
    N = normalizeOrZero( N );
    vec3 E = uLocalViewer != 0 ? normalizeOrZero( -V ) : vec3( 0., 0., 1. );

    vec3 sum = Me.xyz + ambientTerm( uLightModelAmbient.xyz, Ma.xyz );
    for( int i = 0; i < uLightCount; i++ )
        sum += lightTerms( V, N, E, T, i, Ma.xyz, Md.xyz, Ms.xyz, SH );
    // clamp to [0, 1] as OpenGL does (a NaN channel becomes 0 under min/max clamping)
    return clamp( vec4( sum, Md.w ), 0., 1. );
}
// ---- end of ADS lighting ----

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
    fFragColor = ( ADSLightModel( vECpos, normal, vec3( 0. ), gl_FrontFacing ) ) * texture( uTexUnit, vTexCoord );
}
