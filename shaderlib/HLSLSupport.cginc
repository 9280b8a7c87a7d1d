// HLSLSupport.cginc -- Prism shader library
//
// Type names and constants that Unity-style Cg/HLSL code takes for granted,
// spelled so that glslang's HLSL front end accepts them. Everything else in
// the library includes this file first. See docs/SHADERLIB.md.

#if !defined(HLSL_SUPPORT_INCLUDED)
#define HLSL_SUPPORT_INCLUDED

// ---------------------------------------------------------------------------
// 'fixed' precision. glslang knows no 'fixed' type; it becomes 'half'.
// glslang itself lowers 'half' to a 32-bit float unless 16-bit types are
// switched on, so today every one of these is a plain float type.
// ---------------------------------------------------------------------------
#define fixed    half
#define fixed2   half2
#define fixed3   half3
#define fixed4   half4
#define fixed2x2 half2x2
#define fixed3x3 half3x3
#define fixed4x4 half4x4

// ---------------------------------------------------------------------------
// Coordinates used by light attenuation and (later) shadow lookups.
// Full precision: squared light-space distances need the mantissa.
// ---------------------------------------------------------------------------
#define unityShadowCoord    float
#define unityShadowCoord2   float2
#define unityShadowCoord3   float3
#define unityShadowCoord4   float4
#define unityShadowCoord4x4 float4x4

// ---------------------------------------------------------------------------
// Constants (written out to 11 significant digits; float rounds them).
// ---------------------------------------------------------------------------
#define UNITY_PI         3.14159265359
// The largest finite 16-bit float. Under prism compile --half a value beyond
// it turns into infinity when it becomes a `half`; PrismHalfRange clamps it
// first (and is nothing in 32-bit builds, so float results do not change).
#define HALF_MAX         65504.0
#if defined(PRISM_HALF_PRECISION)
	#define PrismHalfRange(x) min((x), HALF_MAX)
#else
	#define PrismHalfRange(x) (x)
#endif
#define UNITY_TWO_PI     6.28318530718
#define UNITY_FOUR_PI    12.56637061436
#define UNITY_HALF_PI    1.57079632679
#define UNITY_INV_PI     0.31830988618
#define UNITY_INV_TWO_PI 0.15915494309

// Zero-fill a struct before writing only some of its members.
#define UNITY_INITIALIZE_OUTPUT(type, name) name = (type)0;

#endif // HLSL_SUPPORT_INCLUDED
