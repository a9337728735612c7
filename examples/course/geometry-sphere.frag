#version 330 compatibility
// geometry-sphere.frag -- per-fragment ADS lighting of what the geometry
// shader emitted, with a light above and to the right of the eye.

uniform vec3  uColor;
uniform float uKa, uKd, uKs, uShininess;

in vec3 gNormal;
in vec3 gECpos;

const vec3 LIGHT = vec3(5., 5., 5.);   // eye coordinates

void main()
{
    vec3 N = normalize(gNormal);
    vec3 L = normalize(LIGHT - gECpos);
    vec3 E = normalize(-gECpos);
    vec3 R = reflect(-L, N);
    float diffuse = max(dot(N, L), 0.);
    float specular = diffuse > 0. ? pow(max(dot(R, E), 0.), uShininess) : 0.;
    gl_FragColor = vec4(uKa * uColor + uKd * diffuse * uColor + uKs * specular * vec3(1.), 1.);
}
