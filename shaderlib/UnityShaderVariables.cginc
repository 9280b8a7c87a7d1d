// UnityShaderVariables.cginc -- Prism shader library
//
// The built-in global uniforms the runtime fills: transforms, camera, the
// current pixel light's position, the four vertex lights and the spherical
// harmonics ambient. Each is an ordinary global, so glslang places it in the
// one "$Global" uniform block; offsets come from reflection, never from the
// order written here. Meanings and units: docs/SHADERLIB.md.
//
// The first group is what the forward renderer has always filled. The rest,
// Unity's other engine-set uniforms, sit between `#pragma prism_optional_begin`
// and `_end`: the compiler keeps such a declaration only in a stage whose code
// reaches it (compiler/optional_declarations.h), so a shader that reads none
// of them compiles exactly as it did without them.

#if !defined(UNITY_SHADER_VARIABLES_INCLUDED)
#define UNITY_SHADER_VARIABLES_INCLUDED

#include "HLSLSupport.cginc"

// --- transforms (column vectors: clip = mul(M, float4(p, 1))) -------------
float4x4 unity_ObjectToWorld;   // object -> world
float4x4 unity_WorldToObject;   // inverse of unity_ObjectToWorld
float4x4 unity_MatrixVP;        // world -> clip (projection * view)

#define UNITY_MATRIX_M   unity_ObjectToWorld
#define UNITY_MATRIX_VP  unity_MatrixVP
#define UNITY_MATRIX_MVP mul(unity_MatrixVP, unity_ObjectToWorld)

// --- camera -----------------------------------------------------------------
float3 _WorldSpaceCameraPos;    // camera position, world space

// --- the pixel light of this pass ------------------------------------------
// Directional: (unit direction towards the light, 0).
// Point / spot: (world position, 1).
float4 _WorldSpaceLightPos0;

// --- up to four per-vertex point lights (base pass, VERTEXLIGHT_ON) ---------
// Component k of each vector belongs to vertex light k.
float4 unity_4LightPosX0;       // world x of lights 0..3
float4 unity_4LightPosY0;       // world y of lights 0..3
float4 unity_4LightPosZ0;       // world z of lights 0..3
float4 unity_4LightAtten0;      // 25 / range^2 of lights 0..3
float4 unity_LightColor[8];     // [k].rgb: colour of vertex light k (k < 4 used)

// --- spherical harmonics ambient, order 2 (9 coefficients per channel) ------
// Packed so that for a unit normal n:
//   c = dot(unity_SHAc, float4(n, 1))
//     + dot(unity_SHBc, float4(n.x*n.y, n.y*n.z, n.z*n.z, n.z*n.x))
//     + unity_SHC.c * (n.x*n.x - n.y*n.y)
float4 unity_SHAr;
float4 unity_SHAg;
float4 unity_SHAb;
float4 unity_SHBr;
float4 unity_SHBg;
float4 unity_SHBb;
float4 unity_SHC;               // .rgb used

#pragma prism_optional_begin

// --- transforms, as Unity's fixed-function state names them -----------------
float4x4 glstate_matrix_mvp;                   // object -> clip
float4x4 glstate_matrix_modelview0;            // object -> view
float4x4 glstate_matrix_invtrans_modelview0;   // inverse transpose of modelview0
float4x4 glstate_matrix_transpose_modelview0;  // transpose of modelview0
float4x4 glstate_matrix_projection;            // view -> clip
float4x4 unity_MatrixV;                        // world -> view (right-handed, camera looks down -z)
float4x4 unity_MatrixInvV;                     // view -> world
float4   unity_WorldTransformParams;           // w: -1 for a mirrored object, else 1
float4   unity_LODFade;                        // x: fade 0..1, y: fade quantized to 16 levels

// --- camera -----------------------------------------------------------------
float4   _ProjectionParams;          // (flip of y: 1 or -1, near, far, 1/far)
float4   _ScreenParams;              // (width, height, 1 + 1/width, 1 + 1/height) in pixels
float4   _ZBufferParams;             // (1 - far/near, far/near, x/far, y/far)
float4   unity_OrthoParams;          // (half width, half height, unused, 1 ortho / 0 perspective)
float4x4 unity_CameraProjection;     // the camera's projection (view -> clip)
float4x4 unity_CameraInvProjection;  // its inverse
float4x4 unity_CameraToWorld;        // camera -> world
float4x4 unity_WorldToCamera;        // world -> camera
float4   unity_CameraWorldClipPlanes[6];  // left, right, bottom, top, near, far: (normal, distance)

// --- time (seconds since the scene's start, t) ------------------------------
float4 _Time;            // (t/20, t, 2t, 3t)
float4 _SinTime;         // sin of (t/8, t/4, t/2, t)
float4 _CosTime;         // cos of (t/8, t/4, t/2, t)
float4 unity_DeltaTime;  // (dt, 1/dt, smoothed dt, 1/smoothed dt)

// --- lights -------------------------------------------------------------------
float4 _LightPositionRange;        // (point light position, 1/range)
float4 unity_LightPosition[8];     // view-space position (or direction, w = 0) of vertex light k
float4 unity_LightAtten[8];        // spot (cos(angle/2), 1/(cos(angle/4) - cos(angle/2))), quadratic, range^2
float4 unity_SpotDirection[8];     // view-space spot direction of vertex light k

// --- ambient ----------------------------------------------------------------
float4 unity_AmbientSky;
float4 unity_AmbientEquator;
float4 unity_AmbientGround;
float4 glstate_lightmodel_ambient;  // half the flat ambient colour (Unity 5.x)
float4 unity_IndirectSpecColor;     // average colour of the sky's reflection

// --- shadows (Prism renders no shadow maps: "no shadows" values) -------------
float4 _LightShadowData;               // (1 - strength, unused, fade scale, fade offset)
float4 unity_ShadowFadeCenterAndType;  // (fade sphere centre, 1 for a sphere fade)
float4 unity_LightShadowBias;          // (depth bias, 1 for pancaking, normal bias, unused)
float4x4 unity_WorldToShadow[4];       // world -> shadow map, per cascade
float4 _LightSplitsNear;               // view depth where cascade k starts
float4 _LightSplitsFar;                // view depth where cascade k ends
float4 unity_ShadowSplitSpheres[4];    // cascade k's bounding sphere (centre, unused)
float4 unity_ShadowSplitSqRadii;       // its squared radius

// --- fog ------------------------------------------------------------------------
float4 unity_FogColor;   // fog colour, in the scene's colour space
float4 unity_FogParams;  // (density/sqrt(ln 2), density/ln 2, -1/(end - start), end/(end - start))

// --- reflection probes ----------------------------------------------------------
samplerCUBE unity_SpecCube0;      // the probe, RGBM or HDR
samplerCUBE unity_SpecCube1;      // the probe blended with it
float4 unity_SpecCube0_HDR;       // DecodeHDR's instructions for unity_SpecCube0
float4 unity_SpecCube0_BoxMax;    // box projection: box bounds, world
float4 unity_SpecCube0_BoxMin;    //   (.w of BoxMin: blend weight of probe 0)
float4 unity_SpecCube0_ProbePosition;  // probe position (w = 1: box projection on)
float4 unity_SpecCube1_HDR;
float4 unity_SpecCube1_BoxMax;
float4 unity_SpecCube1_BoxMin;
float4 unity_SpecCube1_ProbePosition;

// --- colour-space constants (per the scene's colour space; docs/SHADERLIB.md) ---
half4 unity_ColorSpaceGrey;       // 0.5 grey
half4 unity_ColorSpaceDouble;     // 2.0 as a colour multiplier
half4 unity_ColorSpaceLuminance;  // rgb: luminance weights, w: 1 in linear space

// --- lightmaps ----------------------------------------------------------------
sampler2D unity_Lightmap;
sampler2D unity_LightmapInd;
sampler2D unity_DynamicLightmap;
float4 unity_LightmapST;          // tiling (xy) and offset (zw) of the lightmap uv
float4 unity_DynamicLightmapST;

#pragma prism_optional_end

// --- derived names -------------------------------------------------------------
#define UNITY_MATRIX_P     glstate_matrix_projection
#define UNITY_MATRIX_V     unity_MatrixV
#define UNITY_MATRIX_I_V   unity_MatrixInvV
#define UNITY_MATRIX_MV    glstate_matrix_modelview0
#define UNITY_MATRIX_T_MV  glstate_matrix_transpose_modelview0
#define UNITY_MATRIX_IT_MV glstate_matrix_invtrans_modelview0
#define UNITY_LIGHTMODEL_AMBIENT (glstate_lightmodel_ambient * 2)

// Texture matrices of the fixed-function pipeline: always the identity.
#define UNITY_MATRIX_TEXTURE0 float4x4(1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1)
#define UNITY_MATRIX_TEXTURE1 UNITY_MATRIX_TEXTURE0
#define UNITY_MATRIX_TEXTURE2 UNITY_MATRIX_TEXTURE0
#define UNITY_MATRIX_TEXTURE3 UNITY_MATRIX_TEXTURE0

#endif // UNITY_SHADER_VARIABLES_INCLUDED
