// UnityCG.cginc -- Prism shader library
//
// Colour-space helpers, object/world/clip transforms, texture tiling, the
// four-vertex-light sum and spherical-harmonics evaluation.
// Exact formulas: docs/SHADERLIB.md.

#if !defined(UNITY_CG_INCLUDED)
#define UNITY_CG_INCLUDED

#include "HLSLSupport.cginc"
#include "UnityShaderVariables.cginc"

// ===========================================================================
// Colour space. The compiler defines UNITY_COLORSPACE_GAMMA for scenes that
// light in gamma space; without it lighting is linear.
// ===========================================================================

// Reflectance of a dielectric at normal incidence (4 %), expressed in the
// active colour space; .a is one minus that reflectance.
// 0.220916301 is the sRGB encoding of 0.04. float4 where Unity has half4:
// glslang's constant folding crashes on a swizzle of a 16-bit constant
// vector (prism compile --half), and the BRDF that reads it is float anyway.
#if defined(UNITY_COLORSPACE_GAMMA)
	#define unity_ColorSpaceDielectricSpec float4(0.220916301, 0.220916301, 0.220916301, 1.0 - 0.220916301)
#else
	#define unity_ColorSpaceDielectricSpec float4(0.04, 0.04, 0.04, 1.0 - 0.04)
#endif

bool IsGammaSpace () {
	#if defined(UNITY_COLORSPACE_GAMMA)
		return true;
	#else
		return false;
	#endif
}

// The exact sRGB transfer curve (IEC 61966-2-1), one channel at a time.
// The linear toe keeps negative inputs negative (no clamping here); pow only
// ever sees its own branch's domain, so no NaN can leak through the select.
float LinearToGammaSpaceExact (float value) {
	float curve = 1.055 * pow(max(value, 0.0031308), 1.0 / 2.4) - 0.055;
	return value <= 0.0031308 ? 12.92 * value : curve;
}

float GammaToLinearSpaceExact (float value) {
	float curve = pow((max(value, 0.04045) + 0.055) / 1.055, 2.4);
	return value <= 0.04045 ? value / 12.92 : curve;
}

float3 LinearToGammaSpace (float3 linRGB) {
	return float3(
		LinearToGammaSpaceExact(linRGB.r),
		LinearToGammaSpaceExact(linRGB.g),
		LinearToGammaSpaceExact(linRGB.b));
}

float3 GammaToLinearSpace (float3 sRGB) {
	return float3(
		GammaToLinearSpaceExact(sRGB.r),
		GammaToLinearSpaceExact(sRGB.g),
		GammaToLinearSpaceExact(sRGB.b));
}

// ===========================================================================
// Transforms
// ===========================================================================

// Object-space point to clip space (w of the input is taken as 1).
float4 UnityObjectToClipPos (float3 pos) {
	return mul(unity_MatrixVP, mul(unity_ObjectToWorld, float4(pos, 1.0)));
}

float4 UnityObjectToClipPos (float4 pos) {
	return UnityObjectToClipPos(pos.xyz);
}

// Unit vector along v for any finite length: divided by its largest
// component first, so the squared length (between 1 and 3) can neither
// underflow (an object scaled by 1e20 makes its world normals 1e-20 long,
// whose square is a float denormal) nor overflow (scaled by 1e-20). Exactly
// 0 for a zero vector, where plain normalize is undefined.
float3 PrismNormalizeAnyLength (float3 v) {
	float largest = max(max(abs(v.x), abs(v.y)), abs(v.z));
	float3 scaled = largest > 0.0 ? v / largest : float3(0.0, 0.0, 0.0);
	return scaled * rsqrt(max(dot(scaled, scaled), 1.0));
}

// Object-space direction to a unit world-space direction.
float3 UnityObjectToWorldDir (float3 dir) {
	return PrismNormalizeAnyLength(mul((float3x3)unity_ObjectToWorld, dir));
}

// Normals transform with the inverse transpose of the object-to-world
// matrix: multiplying the row vector n by the inverse does exactly that.
// The result is unit length, so non-uniform scale is handled.
float3 UnityObjectToWorldNormal (float3 norm) {
	return PrismNormalizeAnyLength(mul(norm, (float3x3)unity_WorldToObject));
}

// Tiling (xy) and offset (zw) of a texture property 'name', held in name_ST.
#define TRANSFORM_TEX(tex, name) ((tex).xy * name##_ST.xy + name##_ST.zw)

// ===========================================================================
// Four point lights per vertex (diffuse only).
// Positions are packed by coordinate: lightPosX holds the x of lights 0..3.
// lightAttenSq is 25 / range^2 per light. 'normal' must be unit length.
// ===========================================================================
float3 Shade4PointLights (
	float4 lightPosX, float4 lightPosY, float4 lightPosZ,
	float3 lightColor0, float3 lightColor1,
	float3 lightColor2, float3 lightColor3,
	float4 lightAttenSq, float3 pos, float3 normal
) {
	// vector from the vertex to each light, one light per component
	float4 dx = lightPosX - pos.x;
	float4 dy = lightPosY - pos.y;
	float4 dz = lightPosZ - pos.z;

	// squared distances, kept away from zero so a light sitting exactly on
	// the vertex gives a finite rsqrt (and no NaN)
	float4 distSq = dx * dx + dy * dy + dz * dz;
	distSq = max(distSq, 1e-6);

	// cosine between the normal and each light direction, clamped at zero
	float4 cosine = (dx * normal.x + dy * normal.y + dz * normal.z) * rsqrt(distSq);
	cosine = max(cosine, 0.0);

	// inverse-square-like falloff that is 1 at the light
	float4 falloff = 1.0 / (1.0 + distSq * lightAttenSq);

	float4 weight = cosine * falloff;
	return lightColor0 * weight.x + lightColor1 * weight.y
	     + lightColor2 * weight.z + lightColor3 * weight.w;
}

// ===========================================================================
// Spherical harmonics (bands 0..2). 'normal' is a unit vector with w = 1.
// The coefficients are linear-space values; see UnityShaderVariables.cginc
// and docs/SHADERLIB.md for the packing.
// ===========================================================================

// Bands 0 and 1: constant + linear terms.
float3 SHEvalLinearL0L1 (float4 normal) {
	return float3(
		dot(unity_SHAr, normal),
		dot(unity_SHAg, normal),
		dot(unity_SHAb, normal));
}

// Band 2: the five quadratic terms.
float3 SHEvalLinearL2 (float4 normal) {
	float4 quad = normal.xyzz * normal.yzzx;    // xy, yz, zz, zx
	float3 fromB = float3(
		dot(unity_SHBr, quad),
		dot(unity_SHBg, quad),
		dot(unity_SHBb, quad));
	float xxMinusYy = normal.x * normal.x - normal.y * normal.y;
	return fromB + unity_SHC.rgb * xxMinusYy;
}

// Diffuse ambient for a normal, returned in the active colour space.
// May be negative (a truncated series); callers clamp.
float3 ShadeSH9 (float4 normal) {
	float3 result = SHEvalLinearL0L1(normal) + SHEvalLinearL2(normal);
	if (IsGammaSpace()) {
		result = LinearToGammaSpace(result);
	}
	return result;
}

#endif // UNITY_CG_INCLUDED
