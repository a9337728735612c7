// glam's normalize_or_zero: v / |v|, or 0 where 1/|v| is not a positive finite number.
vec3 normalizeOrZero( vec3 v )
{
    float rcp = 1. / length( v );
    return ( rcp > 0. && rcp < 3.402823e38 ) ? v * rcp : vec3( 0. );
}
