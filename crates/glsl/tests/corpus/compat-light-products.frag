#version 120
varying vec3 vNormal;
varying vec3 vECpos;
void main()
{
    vec3 n = normalize( vNormal );
    vec3 l = normalize( gl_LightSource[0].position.xyz - vECpos );
    vec4 colour = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
                + gl_FrontLightProduct[0].diffuse * max( dot( n, l ), 0. );
    gl_FragColor = gl_FrontFacing ? colour : gl_BackLightModelProduct.sceneColor + gl_BackLightProduct[0].ambient;
}
