Shader "Consumer/Lambert" {
	Properties {
		_Color ("Color", Color) = (1, 1, 1, 1)
	}
	SubShader {
		Pass {
			Tags { "LightMode" = "ForwardBase" }
			CGPROGRAM
			#pragma vertex LambertVertex
			#pragma fragment LambertFragment
			#include "Lambert Lighting.cginc"
			ENDCG
		}
	}
}
