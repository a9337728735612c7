#version 330 compatibility
// silhouette-body.vert -- the lit body under the outline: the eye-space
// normal and position, for geometry-sphere.frag's lighting.

out vec3 gNormal;
out vec3 gECpos;

void main()
{
    gNormal = normalize(gl_NormalMatrix * gl_Normal);
    vec4 ec = gl_ModelViewMatrix * gl_Vertex;
    gECpos = ec.xyz;
    gl_Position = gl_ProjectionMatrix * ec;
}
