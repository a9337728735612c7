#version 150 core
#extension GL_ARB_explicit_attrib_location : enable
// What OpenGL drivers accept beyond the letter of GLSL, and the less common
// compatibility names: a const initialized from uniforms, a uniform with a
// default, gl_MaxLights, derived matrices, gl_VertexID.
uniform float uScale = 1.;
uniform float uLightX, uLightY, uLightZ;
const vec3 LIGHT = vec3( uLightX, uLightY, uLightZ );   // not constant: drivers accept it

out vec3 vLight;
out vec3 vObjectEye;
flat out int vVertex;

void main()
{
    vec3 sum = vec3( 0. );
    for( int i = 0; i < gl_MaxLights; i++ )
        sum += gl_LightSource[i].diffuse.rgb;
    vLight = LIGHT * sum;
    vObjectEye = ( gl_ModelViewMatrixInverse * vec4( 0., 0., 0., 1. ) ).xyz;
    vVertex = gl_VertexID;
    gl_Position = gl_ProjectionMatrix * gl_ModelViewMatrix * vec4( uScale * gl_Vertex.xyz, 1. );
}
