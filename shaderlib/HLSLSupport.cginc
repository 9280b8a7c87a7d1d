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

// ---------------------------------------------------------------------------
// What a Unity 5.x shader expects of its platform. Prism draws with Vulkan:
// texture row 0 is the top of the image, clip depth runs 0 (near) .. w (far).
// ---------------------------------------------------------------------------
// (Kept when a compiler profile or -D already defines them.)
#if !defined(UNITY_UV_STARTS_AT_TOP)
	#define UNITY_UV_STARTS_AT_TOP 1
#endif
#if !defined(UNITY_NEAR_CLIP_VALUE)
	#define UNITY_NEAR_CLIP_VALUE (0.0)
#endif
#define UNITY_VPOS_TYPE        float4
#define UNITY_POSITION(pos)    float4 pos : SV_POSITION

// Flow-control hints, as glslang's HLSL front end spells them.
#define UNITY_BRANCH  [branch]
#define UNITY_FLATTEN [flatten]
#define UNITY_UNROLL  [unroll]
#define UNITY_LOOP    [loop]

// Constant buffers: named blocks the runtime fills by member name.
#define CBUFFER_START(name) cbuffer name {
#define CBUFFER_END };

// ---------------------------------------------------------------------------
// Textures. Every texture is a combined image sampler (the runtime binds one
// sampler per texture), so the "separate sampler" forms of Unity's macros
// sample the texture with its own sampler. Precision suffixes change nothing:
// glslang samples at full precision.
// ---------------------------------------------------------------------------
#define sampler2D_float   sampler2D
#define sampler2D_half    sampler2D
#define samplerCUBE_float samplerCUBE
#define samplerCUBE_half  samplerCUBE

#define UNITY_DECLARE_TEX2D(tex)                          sampler2D tex
#define UNITY_DECLARE_TEX2D_NOSAMPLER(tex)                sampler2D tex
#define UNITY_SAMPLE_TEX2D(tex, coord)                    tex2D(tex, coord)
#define UNITY_SAMPLE_TEX2D_SAMPLER(tex, samplertex, coord) tex2D(tex, coord)
#define UNITY_SAMPLE_TEX2D_LOD(tex, coord, lod)           tex2Dlod(tex, float4((coord), 0.0, (lod)))
#define UNITY_SAMPLE_TEX2D_SAMPLER_LOD(tex, samplertex, coord, lod) tex2Dlod(tex, float4((coord), 0.0, (lod)))
#define UNITY_DECLARE_TEXCUBE(tex)                        samplerCUBE tex
#define UNITY_DECLARE_TEXCUBE_NOSAMPLER(tex)              samplerCUBE tex
#define UNITY_SAMPLE_TEXCUBE(tex, coord)                  texCUBE(tex, coord)
#define UNITY_SAMPLE_TEXCUBE_LOD(tex, coord, lod)         texCUBElod(tex, float4((coord), (lod)))
#define UNITY_SAMPLE_TEXCUBE_SAMPLER(tex, samplertex, coord) texCUBE(tex, coord)
#define UNITY_SAMPLE_TEXCUBE_SAMPLER_LOD(tex, samplertex, coord, lod) texCUBElod(tex, float4((coord), (lod)))
#define UNITY_PASS_TEXCUBE(tex)                           tex
#define UNITY_PASS_TEXCUBE_SAMPLER(tex, samplertex)       tex
#define UNITY_ARGS_TEXCUBE(tex)                           samplerCUBE tex

// Depth textures hold the raw depth-buffer value in .r.
#define UNITY_DECLARE_DEPTH_TEXTURE(tex)      sampler2D_float tex
#define SAMPLE_DEPTH_TEXTURE(tex, uv)         (tex2D(tex, uv).r)
#define SAMPLE_DEPTH_TEXTURE_PROJ(tex, uv)    (tex2Dproj(tex, uv).r)
#define SAMPLE_DEPTH_TEXTURE_LOD(tex, uv)     (tex2Dlod(tex, uv).r)
#define SAMPLE_RAW_DEPTH_TEXTURE(tex, uv)     (tex2D(tex, uv))

// Projective lookups take the float4 as it is.
#define UNITY_PROJ_COORD(a) (a)

// Shadow maps hold depth in .r; a point is lit where its depth (coord.z) is
// not behind the stored one (depth grows away from the light).
#define UNITY_DECLARE_SHADOWMAP(tex) sampler2D_float tex
#define UNITY_SAMPLE_SHADOW(tex, coord) ((coord).z <= tex2D(tex, (coord).xy).r ? 1.0 : 0.0)
#define UNITY_SAMPLE_SHADOW_PROJ(tex, coord) \
	((coord).z / (coord).w <= tex2D(tex, (coord).xy / (coord).w).r ? 1.0 : 0.0)

#endif // HLSL_SUPPORT_INCLUDED
