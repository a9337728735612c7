#version 120
precision mediump float;
uniform sampler2D uTexUnit;
varying vec3 vNormal;
varying vec3 vLightDir;

void main()
{
    vec3 n = normalize( vNormal );
    vec3 l = normalize( vLightDir );
    float diffuse = max( dot( n, l ), 0. );
    vec4 texel = texture2D( uTexUnit, gl_TexCoord[0].st );
    vec4 lit = gl_FrontMaterial.emission + gl_FrontMaterial.ambient * gl_LightModel.ambient
             + gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse * diffuse;
    gl_FragColor = vec4( lit.rgb * texel.rgb * gl_Color.rgb, 1. );
}
