// ---- ADS lighting: shadelab_light, line for line ----
// One copy, shaders/lib/ads.glsl, spliced into each built-in program that lights.
// Symbols (the chapter's Figure 6.1), all unit vectors in eye coordinates:
//   N normal, L point -> light, E point -> eye, R = 2(N.L)N - L, H = normalize(L + E),
//   T tangent (brush direction), SH shininess.
// c = e_m + a_m*a_scene + sum_i att_i*spot_i*(a_m*a_i [OpenGL rule only scaled] + d_m*d_i*max(N.L,0)
//     + s_m*s_i*f_i*S^SH), clamped to [0,1]  (OpenGL 2.1 eq. 2.1; the chapter's A + D + S).
// The rules come from the state: uSpecularRule (0 R.E, 1 N.H, 2 anisotropic along T,
// 3 along N x T) and uAmbientRule (0 OpenGL, 1 the book's "attenuation does not act on
// the ambient light component").

#include "normalize.glsl"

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

// L, the unit vector from eye-space point V to light i, and in w the distance to a positional
// light (0 for a directional one, w = 0: it shines from xyz) (shadelab_light::light_vector).
vec4 lightVector( int i, vec3 V )
{
    vec4 P = uLightSource[i].position;
    if( P.w == 0. )
        return vec4( normalizeOrZero( P.xyz ), 0. );
    vec3 toLight = P.xyz / P.w - V;
    float d = length( toLight );
    return vec4( ( d > 0. && d < 3.402823e38 ) ? toLight / d : vec3( 0. ), d );
}

// One light's ambient + diffuse + specular at eye-space point V (shadelab_light::light_terms),
// and its specular term alone in `specular`.
// diffuseCosine >= 0: the diffuse cosine the program computed elsewhere (the chapter's spot
// shader interpolates its vertices' vLightIntensity); negative: max(N.L, 0) here.
vec3 lightTerms( vec3 V, vec3 N, vec3 E, vec3 T, float diffuseCosine, int i, vec3 Ma, vec3 Md, vec3 Ms, float SH,
                 out vec3 specular )
{
    bool positional = uLightSource[i].position.w != 0.;
    vec4 toLight = lightVector( i, V );
    vec3 L = toLight.xyz;
    float d = toLight.w;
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
    float lambertCosine = diffuseCosine >= 0. ? diffuseCosine : lambert( N, L );
    vec3 diffuse = diffuseTerm( uLightSource[i].diffuse.xyz, Md, lambertCosine ) * scale;
    specular = specularTerm( uLightSource[i].specular.xyz, Ms, NdotL, power ) * scale;
    return ambient + diffuse + specular;
}

// The lit colour at eye-space point V with normal N and tangent T as primary and secondary
// colour (shadelab_light::shade_separate), on the front or the back: two-sided lighting lights
// back faces with -N and the back material (OpenGL 2.1 section 2.14.1). Under
// GL_SEPARATE_SPECULAR_COLOR (uSeparateSpecular) the specular sum is the secondary colour,
// which texturing does not modulate; otherwise the secondary colour is black.
// diffuseCosine: see lightTerms (-1.: computed here).
vec4 ADSLightModelSeparate( vec3 V, vec3 N, vec3 T, bool front, float diffuseCosine, out vec4 secondary )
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
    vec3 specularSum = vec3( 0. );
    for( int i = 0; i < uLightCount; i++ )
    {
        vec3 specular;
        sum += lightTerms( V, N, E, T, diffuseCosine, i, Ma.xyz, Md.xyz, Ms.xyz, SH, specular );
        specularSum += specular;
    }
    // clamp to [0, 1] as OpenGL does (a NaN channel becomes 0 under min/max clamping)
    if( uSeparateSpecular != 0 )
    {
        secondary = vec4( clamp( specularSum, 0., 1. ), 0. );
        return clamp( vec4( sum - specularSum, Md.w ), 0., 1. );
    }
    secondary = vec4( 0. );
    return clamp( vec4( sum, Md.w ), 0., 1. );
}

// The lit colour (shadelab_light::shade): the primary and secondary colours summed
// (OpenGL 2.1 section 3.11's colour sum; the primary alone without separate specular).
vec4 ADSLightModel( vec3 V, vec3 N, vec3 T, bool front, float diffuseCosine )
{
    vec4 secondary;
    vec4 primary = ADSLightModelSeparate( V, N, T, front, diffuseCosine, secondary );
    return uSeparateSpecular != 0 ? clamp( primary + secondary, 0., 1. ) : primary;
}
// ---- end of ADS lighting ----
