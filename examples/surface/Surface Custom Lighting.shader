// A surface shader with its own lighting function, in the GI form Unity 5
// surface shaders use: Lighting<Name>(s, gi) with Lighting<Name>_GI, the
// ambient gathered by UnityGlobalIllumination. Its formula is Lambert's,
// written out here, so `prism validate --model lambert` judges what the
// generator makes of a custom model (examples/scenes/surface-custom-lighting.scene.json).
Shader "Prism Examples/Surface Custom Lighting" {
	Properties {
		_Color ("Color", Color) = (1, 1, 1, 1)
		_MainTex ("Albedo (RGB)", 2D) = "white" {}
	}
	SubShader {
		Tags { "RenderType" = "Opaque" }

		CGPROGRAM
		#pragma surface surf SimpleLambert

		sampler2D _MainTex;
		fixed4 _Color;

		struct Input {
			float2 uv_MainTex;
		};

		// The light's diffuse with its clamped cosine, plus the ambient, both times the albedo.
		half4 LightingSimpleLambert (SurfaceOutput s, UnityGI gi) {
			half nl = max(0, dot(s.Normal, gi.light.dir));
			half4 c;
			c.rgb = s.Albedo * (gi.light.color * nl + gi.indirect.diffuse);
			c.a = s.Alpha;
			return c;
		}

		void LightingSimpleLambert_GI (SurfaceOutput s, UnityGIInput data, inout UnityGI gi) {
			gi = UnityGlobalIllumination(data, 1.0, s.Normal);
		}

		void surf (Input IN, inout SurfaceOutput o) {
			fixed4 c = tex2D(_MainTex, IN.uv_MainTex) * _Color;
			o.Albedo = c.rgb;
			o.Alpha = c.a;
		}
		ENDCG
	}
}
