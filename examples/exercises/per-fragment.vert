#version 330 compatibility
// per-fragment.vert -- the vertex shader of exercises 2, 3 and 4: it sets up the
// ADS lighting model's variables for the fragment shader (the chapter's Phong
// vertex shader, Figure 6.5), and passes the colour as the chapter's spot
// shader does (vColor = aColor: the GLIB file's Color).

out vec4 vColor;
out vec3 vNormal;
out vec3 vECpos;

void main( )
{
    vColor = aColor;
    vNormal = normalize( uNormalMatrix * aNormal );
    vECpos = ( uModelViewMatrix * aVertex ).xyz;
    gl_Position = uModelViewProjectionMatrix * aVertex;
}
