#version 330 compatibility
// The chapter's anisotropic sphere (Figure 6.7): the tangent normal to the polar arc.
uniform float uLightX, uLightY, uLightZ;
out vec3 vNs;
out vec3 vTs;
out vec3 vLs;
out vec3 vEs;

void main( )
{
    vec3 ECpos = ( uModelViewMatrix * aVertex ).xyz;
    vNs = normalize( uNormalMatrix * aNormal );
    // the tangent to the sphere normal to the polar arc through the point
    vTs = normalize( uNormalMatrix * cross( vec3( 0., 1., 0. ), aNormal ) );
    vLs = vec3( uLightX, uLightY, uLightZ ) - ECpos;
    vEs = vec3( 0., 0., 0. ) - ECpos;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
