#version 330 compatibility
// Written for shadelab's tests: a head light, diffuse plus specular.
in vec3 gNormal;
in vec3 gECpos;
uniform vec3 uColor = vec3(1., .5, 0.);

void main()
{
    vec3 N = normalize(gNormal);
    vec3 E = normalize(-gECpos);
    float d = max(dot(N, E), 0.);
    float s = pow(d, 40.);
    gl_FragColor = vec4(uColor * (.2 + .8 * d) + vec3(s), 1.);
}
