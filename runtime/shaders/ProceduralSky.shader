// The procedural sky as a full-screen pass: the same function as skyRadiance()
// in procedural_sky.cpp, evaluated per pixel behind the scene. Compiled at build
// time and embedded in the runtime (runtime/CMakeLists.txt); the sky pass
// (sky_pass.cpp) draws it without vertex input, depth test or depth write.
Shader "Hidden/Prism/ProceduralSky" {
  SubShader {
    Pass {
      HLSLPROGRAM
      #pragma vertex SkyVertex
      #pragma fragment SkyFragment

      float4x4 _InverseViewProjection;
      float3 _SkyZenith;
      float3 _SkyHorizon;
      float3 _SkyGround;
      float3 _SunDirection;
      float3 _SunColor;
      float _SunSize;
      float _SunIntensity;
      float _Exposure;
      float _GammaOutput;

      struct V2F {
        float4 position : SV_POSITION;
        float2 ndc : TEXCOORD0;
      };

      V2F SkyVertex (uint id : SV_VertexID) {
        V2F o;
        o.ndc = float2(id == 1 ? 3.0 : -1.0, id == 2 ? 3.0 : -1.0);
        o.position = float4(o.ndc, 1.0, 1.0);
        return o;
      }

      float GammaChannel (float x) {
        return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
      }

      float4 SkyFragment (V2F i) : SV_TARGET {
        float4 nearPoint = mul(_InverseViewProjection, float4(i.ndc, 0.0, 1.0));
        float4 farPoint = mul(_InverseViewProjection, float4(i.ndc, 1.0, 1.0));
        float3 dir = normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
        float3 base;
        if (dir.y < 0) {
          float t = min(1.0, -dir.y * 4.0);
          base = lerp(_SkyHorizon, _SkyGround, t);
        } else {
          base = lerp(_SkyHorizon, _SkyZenith, sqrt(dir.y));
        }
        float cosAngle = dot(dir, _SunDirection);
        float angle = acos(clamp(cosAngle, -1.0, 1.0));
        float sun = 0;
        if (_SunSize > 0) {
          float edge = saturate((_SunSize - angle) / (0.25 * _SunSize));
          sun = edge * _SunIntensity + 0.1 * pow(max(0.0, cosAngle), 64.0);
        }
        float3 color = (base + _SunColor * sun) * _Exposure;
        if (_GammaOutput > 0.5) color = float3(GammaChannel(color.r), GammaChannel(color.g), GammaChannel(color.b));
        return float4(color, 1.0);
      }
      ENDHLSL
    }
  }
}
