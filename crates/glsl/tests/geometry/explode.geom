#version 400 compatibility
// Written for shadelab's tests: uCopies copies of each triangle, copy k
// moved (k + 1) * uExplode along the face normal (object coordinates).
// Only 12 vertices fit: a fifth copy is dropped, as OpenGL drops it.
layout(triangles) in;
layout(triangle_strip, max_vertices = 12) out;

uniform float uExplode;
uniform int uCopies;
flat out int gCopy;

void main()
{
    vec3 a = gl_in[0].gl_Position.xyz;
    vec3 n = normalize(cross(gl_in[1].gl_Position.xyz - a, gl_in[2].gl_Position.xyz - a));
    for (int k = 0; k < uCopies; k++) {
        for (int i = 0; i < 3; i++) {
            gCopy = k;
            vec3 p = gl_in[i].gl_Position.xyz + float(k + 1) * uExplode * n;
            gl_Position = gl_ModelViewProjectionMatrix * vec4(p, 1.);
            EmitVertex();
        }
        EndPrimitive();
    }
}
