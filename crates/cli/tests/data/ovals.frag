#version 330 compatibility
uniform float uAd, uBd, uTol;
uniform vec4 uColor;
in vec2 vST;
void main() {
    gl_FragColor = uColor * vST.s;
}
