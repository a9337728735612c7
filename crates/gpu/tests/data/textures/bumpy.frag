#version 330 compatibility
// The course's bump mapping: glman's Noise3 tilts the normal about x and y.
uniform float uKa;
uniform float uKd;
uniform float uKs;
uniform float uShininess;
uniform float uNoiseAmp;
uniform float uNoiseFreq;
uniform vec4 uColor;
uniform sampler3D Noise3;

in vec3 vMCposition;
in vec3 vN;
in vec3 vL;
in vec3 vE;

vec3 RotateNormal(float angx, float angy, vec3 n)
{
	float cx = cos(angx);
	float sx = sin(angx);
	float cy = cos(angy);
	float sy = sin(angy);
	// rotate about x:
	float yp = n.y * cx - n.z * sx;
	n.z = n.y * sx + n.z * cx;
	n.y = yp;
	// rotate about y:
	float xp = n.x * cy + n.z * sy;
	n.z = -n.x * sy + n.z * cy;
	n.x = xp;
	return normalize(n);
}

void main()
{
	vec4 nvx = texture(Noise3, uNoiseFreq * vMCposition);
	float angx = nvx.r + nvx.g + nvx.b + nvx.a - 2.;	// -1. to +1.
	angx *= uNoiseAmp;
	vec4 nvy = texture(Noise3, uNoiseFreq * vec3(vMCposition.xy, vMCposition.z + 0.5));
	float angy = nvy.r + nvy.g + nvy.b + nvy.a - 2.;
	angy *= uNoiseAmp;

	vec3 Normal = RotateNormal(angx, angy, normalize(vN));
	vec3 Light = normalize(vL);
	vec3 Eye = normalize(vE);

	vec3 ambient = uKa * uColor.rgb;
	float d = max(dot(Normal, Light), 0.);
	vec3 diffuse = uKd * d * uColor.rgb;
	float s = 0.;
	if (dot(Normal, Light) > 0.)
	{
		vec3 ref = normalize(reflect(-Light, Normal));
		s = pow(max(dot(Eye, ref), 0.), uShininess);
	}
	vec3 specular = uKs * s * vec3(1., 1., 1.);
	gl_FragColor = vec4(ambient + diffuse + specular, 1.);
}
