#version 330 compatibility
// The chapter's Phong set-up (Figure 6.5).
out vec3 vNormal;
out vec3 vECpos;

void main()
{
    vNormal = normalize( uNormalMatrix * aNormal );
    vECpos = ( uModelViewMatrix * aVertex ).xyz;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
