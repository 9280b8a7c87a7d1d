// UnityGlobalIllumination.cginc -- Prism shader library
//
// The indirect light of a point: the diffuse ambient (SH, lightmaps) and the
// specular reflection of the reflection probe, gathered into a UnityGI.
// docs/SHADERLIB.md, "Global illumination".

#if !defined(UNITY_GLOBAL_ILLUMINATION_INCLUDED)
#define UNITY_GLOBAL_ILLUMINATION_INCLUDED

#include "HLSLSupport.cginc"
#include "UnityShaderVariables.cginc"
#include "UnityCG.cginc"
#include "UnityLightingCommon.cginc"
#include "UnityShadowLibrary.cginc"

// Mip levels of a reflection probe between perceptual roughness 0 and 1.
#define UNITY_SPECCUBE_LOD_STEPS 6

// What the gathering needs to know about the point and the scene.
struct UnityGIInput {
	UnityLight light;        // the pixel light, attenuation not yet applied
	float3 worldPos;
	half3 worldViewDir;      // unit, towards the eye
	half atten;              // light attenuation (shadows included)
	half3 ambient;           // per-vertex part of the ambient (vertex lights, SH)
	float4 lightmapUV;       // xy: static lightmap uv, zw: dynamic lightmap uv
	float4 boxMax[2];
	float4 boxMin[2];
	float4 probePosition[2];
	float4 probeHDR[2];
};

// The reflection to look up: perceptual roughness and the reflected direction.
struct Unity_GlossyEnvironmentData {
	half roughness;
	half3 reflUVW;
};

#pragma prism_optional_begin

// The SH ambient for a unit world normal, clamped at 0, in the active
// colour space; ambient is added as it is (the per-vertex part).
// (Computed in float: glslang converts to and from half only when told.)
half3 ShadeSHPerPixel (half3 normal, half3 ambient, float3 worldPos) {
	float3 sh = max(0.0, ShadeSH9(float4((float3)normal, 1.0)));
	return (half3)((float3)ambient + sh);
}

// The SH ambient evaluated per vertex: the ambient the vertex passes on.
half3 ShadeSHPerVertex (half3 normal, half3 ambient) {
	return ambient;
}

// Where a ray from worldPos along direction leaves the probe's box, as a
// direction from the probe's centre (box projection; w of cubemapCenter 1 = on).
float3 BoxProjectedCubemapDirection (float3 direction, float3 worldPos, float4 cubemapCenter,
                                     float4 boxMin, float4 boxMax) {
	UNITY_BRANCH
	if (cubemapCenter.w > 0.0) {
		float3 toMax = (boxMax.xyz - worldPos) / direction;
		float3 toMin = (boxMin.xyz - worldPos) / direction;
		float3 exit = (direction > 0.0) ? toMax : toMin;
		float t = min(min(exit.x, exit.y), exit.z);
		direction = worldPos - cubemapCenter.xyz + direction * t;
	}
	return direction;
}

// The probe's radiance along glossIn.reflUVW, from the mip level that
// matches the roughness: mip = r (1.7 - 0.7 r) UNITY_SPECCUBE_LOD_STEPS.
half3 Unity_GlossyEnvironment (UNITY_ARGS_TEXCUBE(tex), half4 hdr, Unity_GlossyEnvironmentData glossIn) {
	float roughness = (float)glossIn.roughness;
	float mip = roughness * (1.7 - 0.7 * roughness) * UNITY_SPECCUBE_LOD_STEPS;
	half4 rgbm = (half4)texCUBElod(tex, float4((float3)glossIn.reflUVW, mip));
	return DecodeHDR(rgbm, hdr);
}

// Direct light with its attenuation, and the diffuse ambient.
UnityGI UnityGI_Base (UnityGIInput data, half occlusion, half3 normalWorld) {
	UnityGI gi;
	gi.light = data.light;
	gi.light.color = data.light.color * data.atten;
	gi.indirect.diffuse = (half3)float3(0.0, 0.0, 0.0);
	gi.indirect.specular = (half3)float3(0.0, 0.0, 0.0);
	#if defined(LIGHTMAP_ON)
		gi.indirect.diffuse = DecodeLightmap((fixed4)tex2D(unity_Lightmap, data.lightmapUV.xy));
	#else
		gi.indirect.diffuse = ShadeSHPerPixel(normalWorld, data.ambient, data.worldPos);
	#endif
	gi.indirect.diffuse *= occlusion;
	return gi;
}

// The probe's reflection (box-projected with UNITY_SPECCUBE_BOX_PROJECTION),
// times occlusion.
half3 UnityGI_IndirectSpecular (UnityGIInput data, half occlusion, Unity_GlossyEnvironmentData glossIn) {
	#if defined(UNITY_SPECCUBE_BOX_PROJECTION)
		glossIn.reflUVW = (half3)BoxProjectedCubemapDirection((float3)glossIn.reflUVW, data.worldPos,
			data.probePosition[0], data.boxMin[0], data.boxMax[0]);
	#endif
	half3 specular = Unity_GlossyEnvironment(UNITY_PASS_TEXCUBE(unity_SpecCube0), (half4)data.probeHDR[0], glossIn);
	return specular * occlusion;
}

UnityGI UnityGlobalIllumination (UnityGIInput data, half occlusion, half3 normalWorld) {
	return UnityGI_Base(data, occlusion, normalWorld);
}

UnityGI UnityGlobalIllumination (UnityGIInput data, half occlusion, half3 normalWorld,
                                 Unity_GlossyEnvironmentData glossIn) {
	UnityGI gi = UnityGI_Base(data, occlusion, normalWorld);
	gi.indirect.specular = UnityGI_IndirectSpecular(data, occlusion, glossIn);
	return gi;
}

#pragma prism_optional_end

#endif // UNITY_GLOBAL_ILLUMINATION_INCLUDED
