#version 330 compatibility
// exercise5-anisotropic-poles.vert -- exercise 5: the anisotropic shader's vertex
// shader, with glman's sphere attribute Tangent, which points along the polar arc
// toward the north pole, as the brush direction.

in vec3 Tangent;

out vec4 vColor;
out vec3 vNormal;
out vec3 vTangent;
out vec3 vECpos;

void main( )
{
    vColor = aColor;
    vNormal = normalize( uNormalMatrix * aNormal );
    // Tangents are directions in the surface: they transform with the modelview.
    vTangent = normalize( mat3( uModelViewMatrix ) * Tangent );
    vECpos = ( uModelViewMatrix * aVertex ).xyz;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
