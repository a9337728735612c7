#version 330 compatibility
// Written for shadelab's tests: each triangle as it came (a pass-through).
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 vNormal[3];
in vec3 vECpos[];
out vec3 gNormal;
out vec3 gECpos;

void main()
{
    for (int i = 0; i < gl_in.length(); i++) {
        gNormal = vNormal[i];
        gECpos = vECpos[i];
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
