#version 120
// noise-displaced-sphere.vert
// Displacement: read Noise3 at the vertex and move the vertex along its normal.

uniform float uDisplace;
uniform float uNoiseFreq;
uniform sampler3D Noise3;

varying vec3 vN;	// normal vector, eye space
varying vec3 vL;	// vector from point to light, eye space

const vec3 LIGHTPOSITION = vec3( 5., 5., 5. );

void
main( )
{
	vec4 nv = texture3D( Noise3, uNoiseFreq * gl_Vertex.xyz );
	float sum = 2. * ( nv.r - .5 ) + ( nv.g - .5 );	// the two lowest octaves: about -1 .. +1
	vec4 displaced = gl_Vertex + vec4( uDisplace * sum * gl_Normal, 0. );

	vec4 ECposition = gl_ModelViewMatrix * displaced;
	vN = normalize( gl_NormalMatrix * gl_Normal );
	vL = LIGHTPOSITION - ECposition.xyz;
	gl_Position = gl_ModelViewProjectionMatrix * displaced;
}
