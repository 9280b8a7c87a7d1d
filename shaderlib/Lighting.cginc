// Lighting.cginc -- Prism shader library
//
// The legacy surface models of Unity's built-in shaders: Lambert (diffuse)
// and Blinn-Phong (diffuse + specular), as lighting functions over a
// SurfaceOutput, in the GI form and the older (lightDir, atten) form.
// docs/SHADERLIB.md, "Lambert and Blinn-Phong".

#if !defined(LIGHTING_INCLUDED)
#define LIGHTING_INCLUDED

#include "HLSLSupport.cginc"
#include "UnityLightingCommon.cginc"
#include "UnityGlobalIllumination.cginc"

struct SurfaceOutput {
	fixed3 Albedo;
	fixed3 Normal;    // unit, world (or tangent) space
	fixed3 Emission;
	half Specular;    // shininess 0..1 (exponent = 128 Specular)
	fixed Gloss;      // specular intensity
	fixed Alpha;
};

#pragma prism_optional_begin

// Diffuse: albedo · light · max(0, n·l).
fixed4 UnityLambertLight (SurfaceOutput s, UnityLight light) {
	fixed diff = max(0, dot(s.Normal, light.dir));
	fixed4 c;
	c.rgb = s.Albedo * light.color * diff;
	c.a = s.Alpha;
	return c;
}

fixed4 LightingLambert (SurfaceOutput s, UnityGI gi) {
	fixed4 c = UnityLambertLight(s, gi.light);
	c.rgb += s.Albedo * gi.indirect.diffuse;
	return c;
}

void LightingLambert_GI (SurfaceOutput s, UnityGIInput data, inout UnityGI gi) {
	gi = UnityGlobalIllumination(data, 1.0, s.Normal);
}

// Diffuse plus specular pow(max(0, n·h), 128 Specular) · Gloss · _SpecColor,
// h the unit half vector of the light and view directions.
fixed4 UnityBlinnPhongLight (SurfaceOutput s, half3 viewDir, UnityLight light) {
	half3 h = normalize(light.dir + viewDir);
	fixed diff = max(0, dot(s.Normal, light.dir));
	float nh = max(0, dot(s.Normal, h));
	float spec = pow(nh, s.Specular * 128.0) * s.Gloss;
	fixed4 c;
	c.rgb = s.Albedo * light.color * diff + light.color * _SpecColor.rgb * spec;
	c.a = s.Alpha;
	return c;
}

fixed4 LightingBlinnPhong (SurfaceOutput s, half3 viewDir, UnityGI gi) {
	fixed4 c = UnityBlinnPhongLight(s, viewDir, gi.light);
	c.rgb += s.Albedo * gi.indirect.diffuse;
	return c;
}

// The Unity 4 forms: a unit direction towards the light and its attenuation.
fixed4 LightingBlinnPhong (SurfaceOutput s, half3 lightDir, half3 viewDir, half atten) {
	UnityLight light;
	light.color = _LightColor0.rgb * atten;
	light.dir = lightDir;
	light.ndotl = max(0, dot(s.Normal, lightDir));
	return UnityBlinnPhongLight(s, viewDir, light);
}
void LightingBlinnPhong_GI (SurfaceOutput s, UnityGIInput data, inout UnityGI gi) {
	gi = UnityGlobalIllumination(data, 1.0, s.Normal);
}

fixed4 LightingLambert (SurfaceOutput s, half3 lightDir, half atten) {
	UnityLight light;
	light.color = _LightColor0.rgb * atten;
	light.dir = lightDir;
	light.ndotl = max(0, dot(s.Normal, lightDir));
	return UnityLambertLight(s, light);
}

#pragma prism_optional_end

#endif // LIGHTING_INCLUDED
