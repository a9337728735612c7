#version 300 es
precision mediump float;
in vec2 vST;
layout( location = 0 ) out vec4 fragColor;

void main()
{
    vec2 uViewport = vST * 2.;        // a local that shadows shadelab's uViewport
    if( uViewport.x > 1.5 )
        discard;
    fragColor = vec4( uViewport, gl_FragCoord.z, 1. );
}
