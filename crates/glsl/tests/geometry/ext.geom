#version 120
#extension GL_EXT_geometry_shader4 : enable
// Written for shadelab's tests: the EXT names, and no layout qualifiers:
// the primitive types come from the GLIB file (GeometryInput/Output).
varying in vec3 vNormal[];
varying out vec3 gNormal;

void main()
{
    for (int i = 0; i < gl_VerticesIn; i++) {
        gNormal = vNormal[i];
        gl_Position = gl_PositionIn[i];
        EmitVertex();
    }
    EndPrimitive();
}
