#version 330 compatibility
// geometry-sphere.geom -- turns one face of an octahedron into a patch of
// sphere: the face is cut into uLevel rows of little triangles, each new
// corner is pushed out to radius uRadius, optionally snapped to a grid of
// uQuantize steps per unit, and each little triangle shrunk toward its own
// centre by uShrink.
layout(triangles) in;
layout(triangle_strip, max_vertices = 240) out;

uniform int   uLevel;     // rows per octahedron face (1 .. 8)
uniform float uRadius;
uniform float uQuantize;  // grid steps per unit; 0: no snapping
uniform float uShrink;    // 1: whole triangles

out vec3 gNormal;         // eye coordinates
out vec3 gECpos;

vec3 V0, V01, V02;        // the face: a corner and its two edges

// The sphere point at face coordinates (s, t).
vec3 OnSphere(float s, float t)
{
    vec3 v = normalize(V0 + s * V01 + t * V02);
    if (uQuantize > 0.)
        v = floor(v * uQuantize + .5) / uQuantize;
    return uRadius * v;
}

void Emit(vec3 p, vec3 centre, vec3 normal)
{
    vec3 q = centre + uShrink * (p - centre);
    gNormal = normalize(gl_NormalMatrix * (uQuantize > 0. ? normal : normalize(q)));
    vec4 ec = gl_ModelViewMatrix * vec4(q, 1.);
    gECpos = ec.xyz;
    gl_Position = gl_ProjectionMatrix * ec;
    EmitVertex();
}

// One little triangle, as its own strip. Snapped to the grid, it is lit
// by its own face normal (a collapsed one by the sphere's), so the facets
// show.
void Triangle(vec3 a, vec3 b, vec3 c)
{
    vec3 centre = (a + b + c) / 3.;
    vec3 face = cross(b - a, c - a);
    vec3 normal = length(face) > 1e-6 ? normalize(face) : normalize(centre);
    Emit(a, centre, normal);
    Emit(b, centre, normal);
    Emit(c, centre, normal);
    EndPrimitive();
}

void main()
{
    V0  = gl_in[0].gl_Position.xyz;
    V01 = gl_in[1].gl_Position.xyz - V0;
    V02 = gl_in[2].gl_Position.xyz - V0;
    int n = clamp(uLevel, 1, 8);
    float d = 1. / float(n);
    // Row r holds the triangles between t = r*d and t = (r+1)*d.
    for (int r = 0; r < n; r++) {
        float t0 = float(r) * d;
        float t1 = t0 + d;
        for (int i = 0; i < n - r; i++) {
            float s0 = float(i) * d;
            Triangle(OnSphere(s0, t0), OnSphere(s0 + d, t0), OnSphere(s0, t1));
            if (i < n - r - 1)
                Triangle(OnSphere(s0 + d, t0), OnSphere(s0 + d, t1), OnSphere(s0, t1));
        }
    }
}
