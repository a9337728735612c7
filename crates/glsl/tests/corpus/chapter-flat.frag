#version 330 compatibility
uniform vec4 uColor;
flat in float vLightIntensity;
out vec4 fFragColor;

void main()
{
    fFragColor = vec4( vLightIntensity * uColor.rgb, 1. );
}
