Shader "Tests/Unity legacy syntax" { Frobnicate On
// Unity 5.4 built-in shaders: a UTF-8 byte-order mark (columns on line 1 count
// from after it), RECT texture properties (2D textures) and AlphaToMask
// True/False (as On/Off).
	Properties {
		_MainTex ("Base (RGB)", RECT) = "white" {}
		_Mask ("Mask", Rect) = "black" {}
		[Toggle] _AlphaToMask ("Alpha to mask", Float) = 1
	}
	SubShader {
		Pass { AlphaToMask True }
		Pass { AlphaToMask False }
		Pass { AlphaToMask [_AlphaToMask] }
	}
}
