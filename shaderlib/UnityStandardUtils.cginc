// UnityStandardUtils.cginc -- Prism shader library
//
// Metallic workflow: split a base colour into the diffuse colour and the
// specular colour at normal incidence, conserving energy.

#if !defined(UNITY_STANDARD_UTILS_INCLUDED)
#define UNITY_STANDARD_UTILS_INCLUDED

#include "HLSLSupport.cginc"
#include "UnityCG.cginc"

// Fraction of light that is not reflected specularly at normal incidence:
// a dielectric keeps 1 - 0.04 (in the active colour space), a metal none.
float OneMinusReflectivityFromMetallic (float metallic) {
	return unity_ColorSpaceDielectricSpec.a * (1.0 - metallic);
}

// metallic = 0: dielectric, specular colour = the dielectric constant.
// metallic = 1: metal, specular colour = albedo, no diffuse.
// Returns the diffuse colour.
float3 DiffuseAndSpecularFromMetallic (
	float3 albedo, float metallic,
	out float3 specColor, out float oneMinusReflectivity
) {
	specColor = lerp(unity_ColorSpaceDielectricSpec.rgb, albedo, metallic);
	oneMinusReflectivity = OneMinusReflectivityFromMetallic(metallic);
	return albedo * oneMinusReflectivity;
}

// A tangent-space normal from a normal-map texel, its xy scaled by bumpScale
// (z rebuilt for unit length; with UNITY_NO_DXT5nm the texel is plain RGB).
half3 UnpackScaleNormal (half4 packednormal, half bumpScale) {
	#if defined(UNITY_NO_DXT5nm)
		float3 normal = (float3)packednormal.xyz * 2.0 - 1.0;
		normal.xy *= (float)bumpScale;
	#else
		float3 normal = (float3)UnpackNormalmapRGorAG(packednormal);
		normal.xy *= (float)bumpScale;
		normal.z = sqrt(1.0 - saturate(dot(normal.xy, normal.xy)));
	#endif
	return (half3)normal;
}

#endif // UNITY_STANDARD_UTILS_INCLUDED
