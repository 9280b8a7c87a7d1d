Shader "Consumer/Unlit" {
	Properties {
		_Color ("Color", Color) = (1, 1, 1, 1)
	}
	SubShader {
		Pass {
			CGPROGRAM
			#pragma vertex UnlitVertex
			#pragma fragment UnlitFragment
			#include "UnityCG.cginc"

			float4 _Color;

			float4 UnlitVertex (float4 position : POSITION) : SV_POSITION {
				return UnityObjectToClipPos(position.xyz);
			}

			float4 UnlitFragment () : SV_TARGET {
				return _Color;
			}
			ENDCG
		}
	}
}
