// Diffuse lighting from the main directional light plus ambient (spherical
// harmonics), for Lambert.shader.
#if !defined(LAMBERT_LIGHTING_INCLUDED)
#define LAMBERT_LIGHTING_INCLUDED

#include "UnityCG.cginc"
#include "UnityLightingCommon.cginc"

float4 _Color;

struct VertexData {
	float4 position : POSITION;
	float3 normal : NORMAL;
};

struct Interpolators {
	float4 position : SV_POSITION;
	float3 normal : TEXCOORD0;
};

Interpolators LambertVertex (VertexData v) {
	Interpolators i;
	i.position = UnityObjectToClipPos(v.position.xyz);
	i.normal = UnityObjectToWorldNormal(v.normal);
	return i;
}

float4 LambertFragment (Interpolators i) : SV_TARGET {
	float3 normal = normalize(i.normal);
	float3 diffuse = _LightColor0.rgb * max(0, dot(normal, _WorldSpaceLightPos0.xyz));
	float3 ambient = max(0, ShadeSH9(float4(normal, 1)));
	return float4(_Color.rgb * (diffuse + ambient), 1);
}

#endif
