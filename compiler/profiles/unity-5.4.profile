# Prism compiler profile: Unity 5.4 (the include files of 5.4.6f3).
#
# The macros Unity's shader compiler predefines for this version, as Prism
# compiles them (docs/UNITY.md, "Compiler profiles"). Each line is one of
#   version: VERSION         the name --unity-version selects (exactly one line)
#   define: NAME [VALUE]     a macro every stage sees; VALUE is the rest of the line, 1 when absent
#   tierN: NAME [VALUE]      a macro only for graphics tier N (1, 2 or 3; --tier, default 3)
#   cginclude: FILE          a file every CGPROGRAM includes first, as Unity's compiler does
#   shortcut: NAME: SETS     a shortcut pragma's keyword sets in this version, over the
#                            built-in table (variants/shortcuts.table, same format)
# Users add or replace a version with `prism compile --unity-profile FILE`.
# SHADER_TARGET, UNITY_COLORSPACE_GAMMA, SHADER_STAGE_*, UNITY_PASS_* and the
# variant's keywords come from the shader and the options, not from here.

version: 5.4

# major*100 + minor*10 + min(patch, 9): 5.4.6 is 546.
define: UNITY_VERSION 546

# The D3D11 path of 5.4's HLSLSupport.cginc is the HLSL glslang compiles:
# SV_POSITION stays a system value (the Cg path turns it into POSITION),
# UNITY_DECLARE_TEX2D is Texture2D + SamplerState, CBUFFER_START is cbuffer,
# UNITY_ATTEN_CHANNEL is r (the runtime's falloff table is R32F), clip-space z
# runs from 0 at the near plane (UNITY_NEAR_CLIP_VALUE 0, as Prism's projection
# does) and UNITY_UV_STARTS_AT_TOP is 1 (Vulkan's framebuffer y points down).
# 5.4 does not know SHADER_API_VULKAN.
define: SHADER_API_D3D11 1
define: SHADER_API_DESKTOP 1

# UNITY_MATRIX_MVP as mul(unity_MatrixVP, unity_ObjectToWorld), the matrices the
# renderer sets per draw, as the bundled library computes it (Unity does the
# same for instanced and stereo draws).
define: UNITY_FORCE_CONCATENATE_MATRICES 1

# Reflection probes: box projection and blending between two probes, on in
# every tier of a desktop build; deferred reflections (UNITY_PASS_DEFERRED only).
define: UNITY_SPECCUBE_BOX_PROJECTION 1
define: UNITY_SPECCUBE_BLENDING 1
define: UNITY_ENABLE_REFLECTION_BUFFERS 1

# Unity 5.4 includes HLSLSupport.cginc and UnityShaderVariables.cginc into every
# CGPROGRAM first. HLSLSupport.cginc (types and macros only) is included here,
# as code like SpeedTreeBillboardCommon.cginc relies on it (`fixed` before any
# include); UnityShaderVariables.cginc is not, so that a program's $Global
# block holds only what it declares, and 5.4's include files include it where
# they use it.
cginclude: HLSLSupport.cginc

# The Standard shader's BRDF per graphics tier, as Unity's defaults choose it.
tier1: UNITY_PBS_USE_BRDF3 1
tier2: UNITY_PBS_USE_BRDF2 1
tier3: UNITY_PBS_USE_BRDF1 1

# Unity 5.4's engine turns LIGHTMAP_OFF and DYNAMICLIGHTMAP_OFF on for objects
# without lightmaps, and its include files test them (UNITY_SHOULD_SAMPLE_SH,
# the Standard shader's main light and ambient): the lightmap sets have no `_`
# choice. DIRLIGHTMAP_OFF is no keyword any more in 5.4 (HLSLSupport.cginc
# defines it when neither directional lightmap keyword is on), and no 5.4
# include file tests SHADOWS_OFF. Unity 5.5 replaced the _OFF keywords by `_`.
shortcut: multi_compile_fwdbase: DIRECTIONAL | LIGHTMAP_OFF LIGHTMAP_ON | _ DIRLIGHTMAP_COMBINED | DYNAMICLIGHTMAP_OFF DYNAMICLIGHTMAP_ON | _ SHADOWS_SCREEN | _ VERTEXLIGHT_ON ; nolightmap=LIGHTMAP_ON nodirlightmap=DIRLIGHTMAP_COMBINED nodynlightmap=DYNAMICLIGHTMAP_ON noshadow=SHADOWS_SCREEN novertexlight=VERTEXLIGHT_ON
shortcut: multi_compile_prepassfinal: LIGHTMAP_OFF LIGHTMAP_ON | _ DIRLIGHTMAP_COMBINED | DYNAMICLIGHTMAP_OFF DYNAMICLIGHTMAP_ON | _ UNITY_HDR_ON ; nolightmap=LIGHTMAP_ON nodirlightmap=DIRLIGHTMAP_COMBINED nodynlightmap=DYNAMICLIGHTMAP_ON
