# Prism compiler profile: Unity 2022.3 LTS (the include files of 2022.3.62f1).
# Format: see unity-5.4.profile; what each line does and why: docs/UNITY.md.

version: 2022.3

# major*100 + minor*10 + min(patch, 9): 2022.3.62 is 202239.
define: UNITY_VERSION 202239

# Vulkan, as Unity builds for it: HLSLSupport.cginc's UNITY_COMPILER_HLSLCC
# path, SV_POSITION kept, separate textures and samplers, UNITY_UV_STARTS_AT_TOP.
define: SHADER_API_VULKAN 1
define: SHADER_API_DESKTOP 1

# That path also sets UNITY_REVERSED_Z: code that reads clip z or depth (the
# fog macros, UNITY_NEAR_CLIP_VALUE) expects the near plane at clip z = w. The
# runtime gives these shaders a reversed projection and flips the viewport's
# depth range, so the depth buffer keeps one convention for every draw.
clip-depth: reversed

# Unity's HLSLcc knows precision-suffixed resource types that no HLSL compiler
# does; 2022.3 declares textures with them on Vulkan. For glslang they are the
# plain types (desktop Vulkan computes in 32-bit floats anyway).
define: sampler1D_half sampler1D
define: sampler1D_float sampler1D
define: sampler2D_half sampler2D
define: sampler2D_float sampler2D
define: sampler3D_half sampler3D
define: sampler3D_float sampler3D
define: samplerCUBE_half samplerCUBE
define: samplerCUBE_float samplerCUBE
define: Texture2D_half Texture2D
define: Texture2D_float Texture2D
define: Texture2DArray_half Texture2DArray
define: Texture2DArray_float Texture2DArray
define: Texture2DMS_half Texture2DMS
define: Texture2DMS_float Texture2DMS
define: Texture3D_half Texture3D
define: Texture3D_float Texture3D
define: TextureCube_half TextureCube
define: TextureCube_float TextureCube
define: TextureCubeArray_half TextureCubeArray
define: TextureCubeArray_float TextureCubeArray

# Unity's compiler includes these into every CGPROGRAM (not HLSLPROGRAM); the
# 2022.3 include files rely on it (AutoLight.cginc reads unity_* variables it
# does not include).
cginclude: HLSLSupport.cginc
cginclude: UnityShaderVariables.cginc
cginclude: UnityShaderUtilities.cginc

# Tier settings of a desktop build: reflection-probe box projection and
# blending, deferred reflections, detail normal maps.
define: UNITY_SPECCUBE_BOX_PROJECTION 1
define: UNITY_SPECCUBE_BLENDING 1
define: UNITY_ENABLE_REFLECTION_BUFFERS 1
define: UNITY_ENABLE_DETAIL_NORMALMAP 1

# Graphics tiers: the tier keyword and the Standard shader's BRDF.
tier1: UNITY_HARDWARE_TIER1 1
tier1: UNITY_PBS_USE_BRDF3 1
tier2: UNITY_HARDWARE_TIER2 1
tier2: UNITY_PBS_USE_BRDF2 1
tier3: UNITY_HARDWARE_TIER3 1
tier3: UNITY_PBS_USE_BRDF1 1

# 2022.3's multi_compile_fwdbase has LIGHTPROBE_SH, which its UnityCG.cginc
# requires for UNITY_SHOULD_SAMPLE_SH (the ambient of surface shaders and
# UnityGlobalIllumination); the renderer turns it on for objects without
# lightmaps. Its SHADOWS_SHADOWMASK and LIGHTMAP_SHADOW_MIXING (baked shadows)
# are left out: Prism draws no shadows.
shortcut: multi_compile_fwdbase: DIRECTIONAL | _ LIGHTMAP_ON | _ DIRLIGHTMAP_COMBINED | _ DYNAMICLIGHTMAP_ON | _ SHADOWS_SCREEN | _ LIGHTPROBE_SH | _ VERTEXLIGHT_ON ; nolightmap=LIGHTMAP_ON nodirlightmap=DIRLIGHTMAP_COMBINED nodynlightmap=DYNAMICLIGHTMAP_ON noshadow=SHADOWS_SCREEN novertexlight=VERTEXLIGHT_ON
