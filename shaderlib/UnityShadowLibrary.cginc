// UnityShadowLibrary.cginc -- Prism shader library
//
// Shadow helpers. Prism renders no shadow maps, so every lookup is "fully
// lit" (1); the fade helpers compute what Unity's do from the "no shadows"
// values the runtime fills (_LightShadowData, unity_ShadowFadeCenterAndType).
// docs/SHADERLIB.md, "Shadows".

#if !defined(UNITY_BUILTIN_SHADOW_LIBRARY_INCLUDED)
#define UNITY_BUILTIN_SHADOW_LIBRARY_INCLUDED

#include "HLSLSupport.cginc"
#include "UnityShaderVariables.cginc"

// The shadow term of the light's shadow map: there is none, so no shadow.
half UnitySampleShadowmap (float4 shadowCoord) {
	return (half)1.0;
}

half UnitySampleShadowmap (float3 vec) {
	return (half)1.0;
}

#pragma prism_optional_begin

// Distance that shadows fade with: the view depth z, or the distance to the
// fade sphere's centre when unity_ShadowFadeCenterAndType.w is 1.
float UnityComputeShadowFadeDistance (float3 worldPos, float z) {
	float sphereDistance = distance(worldPos, unity_ShadowFadeCenterAndType.xyz);
	return lerp(z, sphereDistance, unity_ShadowFadeCenterAndType.w);
}

// 0 = shadow at full strength .. 1 = faded out.
half UnityComputeShadowFade (float fadeDistance) {
	return (half)saturate(fadeDistance * _LightShadowData.z + _LightShadowData.w);
}

#pragma prism_optional_end

#endif // UNITY_BUILTIN_SHADOW_LIBRARY_INCLUDED
