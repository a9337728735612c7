#version 330 compatibility
// geometry-silhouette.vert -- each corner to clip coordinates; the
// geometry shader compares the facing of neighbouring triangles there.

void main()
{
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
