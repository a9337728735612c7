#version 330 compatibility
// geometry-explode.geom -- blows a mesh apart: each triangle flies
// uExplode out along its face normal and leaves a trail of uCopies - 1
// smaller copies behind it.
layout(triangles) in;
layout(triangle_strip, max_vertices = 63) out;

uniform float uExplode;   // how far a triangle flies (eye units)
uniform int   uCopies;    // the triangle and its trail (1 .. 21)

in vec3 vNormal[];
out vec3 gNormal;
out vec3 gECpos;

void main()
{
    vec3 a = gl_in[0].gl_Position.xyz;
    vec3 b = gl_in[1].gl_Position.xyz;
    vec3 c = gl_in[2].gl_Position.xyz;
    vec3 centre = (a + b + c) / 3.;
    vec3 face = normalize(cross(b - a, c - a));
    int copies = clamp(uCopies, 1, 21);
    for (int k = 0; k < copies; k++) {
        // Copy 0 is the triangle itself; the trail shrinks behind it.
        float behind = float(k) / float(copies);
        float size = 1. - behind;
        vec3 offset = uExplode * (1. - .5 * behind) * face;
        for (int i = 0; i < 3; i++) {
            vec3 p = centre + size * (gl_in[i].gl_Position.xyz - centre) + offset;
            gNormal = vNormal[i];
            gECpos = p;
            gl_Position = gl_ProjectionMatrix * vec4(p, 1.);
            EmitVertex();
        }
        EndPrimitive();
    }
}
