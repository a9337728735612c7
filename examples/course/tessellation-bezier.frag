#version 400 compatibility
// tessellation-bezier.frag -- per-fragment ADS lighting of the surface,
// with the light above and to the right of the eye; the back of the
// surface is lit too (its normal turned toward the eye).

uniform vec3  uColor;
uniform float uKa, uKd, uKs, uShininess;

in vec3 teNormal;
in vec3 teECpos;

const vec3 LIGHT = vec3(5., 5., 5.);   // eye coordinates

void main()
{
    vec3 N = normalize(gl_FrontFacing ? teNormal : -teNormal);
    vec3 L = normalize(LIGHT - teECpos);
    vec3 E = normalize(-teECpos);
    vec3 R = reflect(-L, N);
    float diffuse = max(dot(N, L), 0.);
    float specular = diffuse > 0. ? pow(max(dot(R, E), 0.), uShininess) : 0.;
    gl_FragColor = vec4(uKa * uColor + uKd * diffuse * uColor + uKs * specular * vec3(1.), 1.);
}
