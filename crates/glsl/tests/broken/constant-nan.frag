#version 330 compatibility
// A constant expression out of its function's range: naga's constant
// evaluator refuses it and gives no place.
uniform float uX;

void main()
{
	gl_FragColor = vec4(sqrt(-1.), uX, 0., 1.);
}
