#version 330 compatibility
// geometry-sphere.vert -- hands the octahedron's corners, as they are in
// object coordinates, to the geometry shader, which builds the sphere.

void main()
{
    gl_Position = gl_Vertex;
}
