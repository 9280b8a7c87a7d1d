// AutoLight.cginc -- Prism shader library
//
// Attenuation of the pixel light of a forward pass, one definition per light
// type keyword: DIRECTIONAL, DIRECTIONAL_COOKIE, POINT, POINT_COOKIE, SPOT.
// With no light keyword at all the light is treated as DIRECTIONAL.
// No shadows yet: SHADOW_ATTENUATION is 1.
//
// The light textures and unity_WorldToLight exist only in the variants that
// read them (as uniforms they would otherwise sit unused in every variant).
// Exact formulas and texture contents: docs/SHADERLIB.md.

#if !defined(AUTOLIGHT_INCLUDED)
#define AUTOLIGHT_INCLUDED

#include "HLSLSupport.cginc"
#include "UnityShaderVariables.cginc"

#if (defined(DIRECTIONAL) + defined(DIRECTIONAL_COOKIE) + defined(POINT) + defined(POINT_COOKIE) + defined(SPOT)) > 1
	#error "AutoLight.cginc: define at most one of DIRECTIONAL, DIRECTIONAL_COOKIE, POINT, POINT_COOKIE, SPOT"
#endif

// ---------------------------------------------------------------------------
// Shadows: not supported yet, so fully lit. The coordinate macros expand to
// nothing so code written for shadowed lights still compiles.
// ---------------------------------------------------------------------------
#define SHADOW_COORDS(idx1)
#define TRANSFER_SHADOW(a)
#define SHADOW_ATTENUATION(a) 1.0

// Channel of the falloff lookup that holds the value.
#define UNITY_ATTEN_CHANNEL r

// ---------------------------------------------------------------------------
// The falloff lookup: a texture indexed by t = |lightCoord|^2, the squared
// distance to the light divided by range^2 (unity_WorldToLight makes the
// range one unit). Sampled at (t, t); only the first coordinate matters.
// ---------------------------------------------------------------------------
// t is clamped to 1 (where the table is 0 anyway): a tiny range or a far
// point makes t overflow to +inf, and Vulkan leaves sampling at an infinite
// coordinate undefined.
#define PRISM_SAMPLE_FALLOFF(falloffTex, t) \
	tex2D(falloffTex, unityShadowCoord2(min((t), 1.0), min((t), 1.0))).UNITY_ATTEN_CHANNEL

#if defined(POINT)

	sampler2D _LightTexture0;               // falloff lookup
	unityShadowCoord4x4 unity_WorldToLight; // world -> light space / range

	fixed PrismLightAttenuation (float3 worldPos) {
		unityShadowCoord3 lightCoord =
			mul(unity_WorldToLight, unityShadowCoord4(worldPos, 1.0)).xyz;
		unityShadowCoord t = dot(lightCoord, lightCoord);
		return (fixed)PRISM_SAMPLE_FALLOFF(_LightTexture0, t);
	}

#elif defined(POINT_COOKIE)

	samplerCUBE _LightTexture0;             // cookie cube map (alpha used)
	sampler2D _LightTextureB0;              // falloff lookup
	unityShadowCoord4x4 unity_WorldToLight; // world -> light space / range

	fixed PrismLightAttenuation (float3 worldPos) {
		unityShadowCoord3 lightCoord =
			mul(unity_WorldToLight, unityShadowCoord4(worldPos, 1.0)).xyz;
		unityShadowCoord t = dot(lightCoord, lightCoord);
		fixed cookie = (fixed)texCUBE(_LightTexture0, lightCoord).w;
		return (fixed)PRISM_SAMPLE_FALLOFF(_LightTextureB0, t) * cookie;
	}

#elif defined(SPOT)

	sampler2D _LightTexture0;               // spot cookie (alpha used)
	sampler2D _LightTextureB0;              // falloff lookup
	unityShadowCoord4x4 unity_WorldToLight; // world -> spot projection

	// Cookie mask: perspective divide, then move the centre of the cone to
	// the middle of the texture.
	fixed UnitySpotCookie (unityShadowCoord4 lightCoord) {
		return (fixed)tex2D(_LightTexture0, lightCoord.xy / lightCoord.w + 0.5).w;
	}

	// Distance falloff from the undivided light-space position.
	fixed UnitySpotAttenuate (unityShadowCoord3 lightCoord) {
		unityShadowCoord t = dot(lightCoord, lightCoord);
		return (fixed)PRISM_SAMPLE_FALLOFF(_LightTextureB0, t);
	}

	fixed PrismLightAttenuation (float3 worldPos) {
		unityShadowCoord4 lightCoord =
			mul(unity_WorldToLight, unityShadowCoord4(worldPos, 1.0));
		fixed lit = UnitySpotCookie(lightCoord) * UnitySpotAttenuate(lightCoord.xyz);
		// Only the half-space in front of the light is lit. A select rather
		// than a product, so a division by w = 0 behind the light cannot leak.
		return lightCoord.z > 0.0 ? lit : (fixed)0.0;
	}

#elif defined(DIRECTIONAL_COOKIE)

	sampler2D _LightTexture0;               // tiled cookie (alpha used)
	unityShadowCoord4x4 unity_WorldToLight; // world -> cookie uv (xy)

	fixed PrismLightAttenuation (float3 worldPos) {
		unityShadowCoord2 lightCoord =
			mul(unity_WorldToLight, unityShadowCoord4(worldPos, 1.0)).xy;
		return (fixed)tex2D(_LightTexture0, lightCoord).w;
	}

#else // DIRECTIONAL, or no light keyword

	fixed PrismLightAttenuation (float3 worldPos) {
		return (fixed)1.0;
	}

#endif

// Declares 'fixed destName' in the current scope: light attenuation times
// shadowing for the world-space position worldPos (a float3).
#define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) \
	fixed destName = PrismLightAttenuation(worldPos) * (fixed)SHADOW_ATTENUATION(input);

// Shadow macros of Unity 2017+ (no shadows: nothing to carry, fully lit).
#define UNITY_SHADOW_COORDS(idx1)
#define UNITY_TRANSFER_SHADOW(a, coord)
#define UNITY_SHADOW_ATTENUATION(a, worldPos) 1.0

// ---------------------------------------------------------------------------
// The Unity 4/5 interface: LIGHTING_COORDS(idx1, idx2) declares what the
// fragment needs, TRANSFER_VERTEX_TO_FRAGMENT(o) fills it from the vertex 'v'
// in scope, LIGHT_ATTENUATION(i) evaluates it. The light types that attenuate
// carry the world position (interpolating it is exact: it is affine) and
// attenuate exactly as UNITY_LIGHT_ATTENUATION; a directional light carries
// nothing, so no vertex output goes unread.
// ---------------------------------------------------------------------------
#if defined(POINT) || defined(POINT_COOKIE) || defined(SPOT) || defined(DIRECTIONAL_COOKIE)
	#define LIGHTING_COORDS(idx1, idx2) float3 _LightCoord : TEXCOORD##idx1; SHADOW_COORDS(idx2)
	#define TRANSFER_VERTEX_TO_FRAGMENT(a) \
		a._LightCoord = mul(unity_ObjectToWorld, float4(v.vertex.xyz, 1.0)).xyz; TRANSFER_SHADOW(a)
	#define LIGHT_ATTENUATION(a) (PrismLightAttenuation(a._LightCoord) * SHADOW_ATTENUATION(a))
#else
	#define LIGHTING_COORDS(idx1, idx2) SHADOW_COORDS(idx2)
	#define TRANSFER_VERTEX_TO_FRAGMENT(a) TRANSFER_SHADOW(a)
	#define LIGHT_ATTENUATION(a) SHADOW_ATTENUATION(a)
#endif
#define UNITY_LIGHTING_COORDS(idx1, idx2) LIGHTING_COORDS(idx1, idx2)
#define UNITY_TRANSFER_LIGHTING(a, coord) TRANSFER_VERTEX_TO_FRAGMENT(a)

#endif // AUTOLIGHT_INCLUDED
