#include "prism/runtime/engine_uniforms.h"

#include "prism/scene/scene_geometry.h"

#include <cmath>
#include <limits>

#include "prism/runtime/frame_plan.h"
#include "prism/scene/color_space.h"
#include "prism/scene/png.h"
#include "prism/scene/procedural_sky.h"
#include "prism/scene/reflection_probe.h"
#include "prism/scene/unity_textures.h"

namespace prism::runtime {
namespace {

using scene::Mat4;
using scene::Vec3;
using scene::Vec4;

// The reflection probe's box: Unity's skybox probe has no box (ProbePosition.w
// = 0 turns box projection off); a large finite box keeps every uniform finite.
constexpr double kUnboundedBox = 1e30;

const std::vector<EngineUniform> kTable = {
    // transforms
    {"glstate_matrix_mvp", "object to clip", "P · V · M"},
    {"glstate_matrix_modelview0", "object to view", "V · M"},
    {"glstate_matrix_invtrans_modelview0", "normals, object to view", "transpose(inverse(V · M))"},
    {"glstate_matrix_transpose_modelview0", "transposed model-view", "transpose(V · M)"},
    {"glstate_matrix_projection", "view to clip (P)", "Prism's Vulkan projection · diag(1, 1, −1, 1)"},
    {"unity_MatrixV", "world to view (V), right-handed: the camera looks down −Z", "diag(1, 1, −1, 1) · inverse(camera TRS)"},
    {"unity_MatrixInvV", "view to world", "inverse(V)"},
    {"unity_MatrixVP", "world to clip", "P · V"},
    {"unity_ObjectToWorld", "object to world (M)", "the object's TRS; identity for a dynamic batch (world-space vertices)"},
    {"unity_WorldToObject", "world to object", "inverse(M)"},
    {"unity_WorldTransformParams", "w: −1 for a mirroring transform", "(0, 0, 0, det(M) < 0 ? −1 : 1)"},
    {"unity_LODFade", "LOD cross-fade (no LOD groups)", "(1, 1, 0, 0)"},
    // camera
    {"_WorldSpaceCameraPos", "camera position, world space", "camera.position"},
    {"_ProjectionParams", "(flip, near, far, 1/far)", "(1, near, far, 1/far): not flipped; clip y points down, as the target's rows"},
    {"_ScreenParams", "target size", "(w, h, 1 + 1/w, 1 + 1/h)"},
    {"_ZBufferParams", "depth linearisation (depth 0 at near, 1 at far)",
     "(1 − far/near, far/near, (1 − far/near)/far, (far/near)/far)"},
    {"unity_OrthoParams", "orthographic size; w = 1 for orthographic cameras",
     "(size · w/h, size, 0, 1) for an orthographic camera; (5 · w/h, 5, 0, 0) (Unity's default size) for a perspective one"},
    {"unity_CameraProjection", "the camera's projection, OpenGL convention (Camera.projectionMatrix)",
     "[f/a 0 0 0; 0 f 0 0; 0 0 −(far+near)/(far−near) −2·far·near/(far−near); 0 0 −1 0], f = cot(fov/2); orthographic: "
     "[1/(s·a) 0 0 0; 0 1/s 0 0; 0 0 −2/(far−near) −(far+near)/(far−near); 0 0 0 1], s = orthographicSize"},
    {"unity_CameraInvProjection", "inverse of unity_CameraProjection", "inverse(unity_CameraProjection)"},
    {"unity_WorldToCamera", "world to camera, left-handed (+Z forward)", "inverse(camera TRS)"},
    {"unity_CameraToWorld", "camera to world", "camera TRS"},
    {"unity_CameraWorldClipPlanes[6]", "frustum planes, world space: left, right, bottom, top, near, far",
     "(n, d) with unit n pointing inside: dot(n, p) + d ≥ 0 inside"},
    {"unity_StereoEyeIndex", "stereo eye (no stereo)", "0"},
    // time
    {"_Time", "time since the level loaded, t = time.seconds", "(t/20, t, 2t, 3t)"},
    {"_SinTime", "sine of time", "(sin(t/8), sin(t/4), sin(t/2), sin(t))"},
    {"_CosTime", "cosine of time", "(cos(t/8), cos(t/4), cos(t/2), cos(t))"},
    {"unity_DeltaTime", "frame time, dt = time.delta", "(dt, 1/dt, dt, 1/dt) (the smoothed dt is dt)"},
    // lights
    {"_LightColor0", "the pixel light's colour", "colour × intensity × weight, in the scene's colour space; 0 without"},
    {"_WorldSpaceLightPos0", "the pixel light", "directional: (direction towards it, 0); else (position, 1); (0, 0, 1, 0) without"},
    {"_LightPositionRange", "point and spot pixel light", "(position, 1/range); 0 otherwise"},
    {"_LightProjectionParams", "point light shadow projection (no shadows)", "0"},
    {"unity_WorldToLight", "world to light space of the pixel light", "docs/SCENE.md, \"Light data\"; 0 without"},
    {"unity_4LightPosX0", "x of vertex lights 0..3", "world x; 0 for unused"},
    {"unity_4LightPosY0", "y of vertex lights 0..3", "world y; 0 for unused"},
    {"unity_4LightPosZ0", "z of vertex lights 0..3", "world z; 0 for unused"},
    {"unity_4LightAtten0", "vertex light attenuation", "25/range²; 0 for unused"},
    {"unity_LightColor[8]", "vertex light colours", "colour × intensity × weight of vertex lights 0..3; 0 for the rest; a Vertex pass: its 8 lights (docs/SCENE.md)"},
    {"unity_LightColor0", "legacy: vertex light 0's colour", "unity_LightColor[0].rgb"},
    {"unity_LightColor1", "legacy: vertex light 1's colour", "unity_LightColor[1].rgb"},
    {"unity_LightColor2", "legacy: vertex light 2's colour", "unity_LightColor[2].rgb"},
    {"unity_LightColor3", "legacy: vertex light 3's colour", "unity_LightColor[3].rgb"},
    {"unity_LightPosition[8]", "vertex lights, view space (V)", "(V · position, 1); (0, 0, 1, 0) for unused; a Vertex pass: (V · towards the light, 0) for directional lights"},
    {"unity_LightAtten[8]", "vertex light attenuation", "(−1, 1, 25/range², range²) (point lights); (−1, 1, 0, 0) for unused; a Vertex pass: spot lights (cos(θ/2), 1/(cos(θ/4) − cos(θ/2)), 25/range², range²)"},
    {"unity_SpotDirection[8]", "vertex spot directions, view space", "(0, 0, 1, 0) (vertex lights are point lights); a Vertex pass: (V · −forward, 0) for spot lights"},
    // ambient
    {"unity_SHAr", "L2 SH, red: linear and constant terms", "docs/SHADERLIB.md; ambient and SH lights, linear"},
    {"unity_SHAg", "L2 SH, green", "as unity_SHAr"},
    {"unity_SHAb", "L2 SH, blue", "as unity_SHAr"},
    {"unity_SHBr", "L2 SH, red: quadratic terms", "as unity_SHAr"},
    {"unity_SHBg", "L2 SH, green: quadratic terms", "as unity_SHAr"},
    {"unity_SHBb", "L2 SH, blue: quadratic terms", "as unity_SHAr"},
    {"unity_SHC", "L2 SH: x² − y² term", "as unity_SHAr; 0 in ForwardAdd"},
    {"unity_AmbientSky", "gradient ambient: sky", "sky: zenith; else ambient colour; × intensity, scene colour space, alpha 1"},
    {"unity_AmbientEquator", "gradient ambient: equator", "sky: horizon; else ambient colour; as unity_AmbientSky"},
    {"unity_AmbientGround", "gradient ambient: ground", "sky: ground; else ambient colour; as unity_AmbientSky"},
    {"glstate_lightmodel_ambient", "legacy ambient (UNITY_LIGHTMODEL_AMBIENT is twice it)", "unity_AmbientSky / 2"},
    {"unity_IndirectSpecColor", "the probe's mean colour", "mean of the probe's radiance over the sphere, alpha 1"},
    {"unity_OcclusionMaskSelector", "shadowmask channel (no shadowmask)", "0"},
    {"unity_ProbesOcclusion", "light probe occlusion (none)", "(1, 1, 1, 1)"},
    // colour space
    {"unity_ColorSpaceGrey", "mid grey", "gamma (0.5, 0.5, 0.5, 0.5); linear (0.214041144, …, 0.5)"},
    {"unity_ColorSpaceDouble", "2 in the colour space", "gamma (2, 2, 2, 2); linear (4.59479380, …, 2)"},
    {"unity_ColorSpaceDielectricSpec", "dielectric F0, 1 − F0",
     "gamma (0.220916301, …, 1 − 0.220916301); linear (0.04, 0.04, 0.04, 0.96)"},
    {"unity_ColorSpaceLuminance", "luminance weights; w = 1 in linear",
     "gamma (0.22, 0.707, 0.071, 0); linear (0.0396819152, 0.458021790, 0.00609653955, 1)"},
    // textures
    {"_X_ST", "tiling and offset of texture property X", "the material's, else (1, 1, 0, 0)"},
    {"_X_TexelSize", "texel size of texture property X", "(1/width, 1/height, width, height) of the bound texture"},
    {"_X_HDR", "DecodeHDR instructions of texture property X", "(1, 1, 0, 0): textures are 8-bit or float, not RGBM"},
    // fog
    {"unity_FogColor", "fog colour", "fog.color in the scene's colour space"},
    {"unity_FogParams", "fog factors",
     "(density/√ln2, density/ln2, −1/(end − start), end/(end − start)), from the scene's fog (defaults when absent)"},
    // reflection probe
    {"unity_SpecCube0", "reflection probe (cube texture)", "the skybox, else the sky, else the ambient colour; 64² faces, 7 mips by roughness"},
    {"unity_SpecCube0_HDR", "DecodeHDR instructions", "(1, 1, 0, 0): texels are float with alpha 1"},
    {"unity_SpecCube0_BoxMin", "probe box; w = blend weight", "(−1e30, −1e30, −1e30, 1)"},
    {"unity_SpecCube0_BoxMax", "probe box", "(1e30, 1e30, 1e30, 1)"},
    {"unity_SpecCube0_ProbePosition", "probe position; w > 0 for box projection", "(0, 0, 0, 0)"},
    {"unity_SpecCube1", "second probe (cube texture)", "the same cube as unity_SpecCube0"},
    {"unity_SpecCube1_HDR", "second probe", "(1, 1, 0, 0)"},
    {"unity_SpecCube1_BoxMin", "second probe", "(−1e30, −1e30, −1e30, 1)"},
    {"unity_SpecCube1_BoxMax", "second probe", "(1e30, 1e30, 1e30, 1)"},
    {"unity_SpecCube1_ProbePosition", "second probe", "(0, 0, 0, 0)"},
    // shadows: none
    {"_LightShadowData", "shadow strength and fade", "(1, 1, 0, 1): x = 1 − strength = 1, so a shadow sample attenuates nothing"},
    {"unity_ShadowFadeCenterAndType", "shadow fade centre", "(0, 0, 0, 0)"},
    {"unity_ShadowSplitSpheres[4]", "cascade spheres", "0"},
    {"unity_ShadowSplitSqRadii", "cascade radii²", "0"},
    {"unity_LightShadowBias", "shadow caster bias", "0"},
    {"_LightSplitsNear", "cascade near planes", "0"},
    {"_LightSplitsFar", "cascade far planes", "0"},
    {"unity_WorldToShadow[4]", "world to shadow map", "0"},
    {"unity_ShadowColor", "subtractive shadow colour", "0"},
    {"_ShadowMapTexture", "shadow map (texture)", "white (variants with shadow keywords are never drawn)"},
    {"_LightTexture0", "the pixel light's cookie or falloff (texture)", "docs/SCENE.md, \"Light data\"; gray without"},
    {"_LightTextureB0", "the pixel light's falloff (texture)", "docs/SCENE.md, \"Light data\"; gray without"},
    // lightmaps and light probe volumes: none
    {"unity_LightmapST", "lightmap tiling (no lightmaps)", "(1, 1, 0, 0)"},
    {"unity_DynamicLightmapST", "dynamic lightmap tiling (no lightmaps)", "(1, 1, 0, 0)"},
    {"unity_Lightmap_HDR", "lightmap decoding (no lightmaps)", "(1, 1, 0, 0)"},
    {"unity_DynamicLightmap_HDR", "dynamic lightmap decoding (no lightmaps)", "(1, 1, 0, 0)"},
    {"unity_Lightmap", "lightmap (texture; no lightmaps)", "black"},
    {"unity_LightmapInd", "directional lightmap (texture; no lightmaps)", "black"},
    {"unity_DynamicLightmap", "dynamic lightmap (texture; no lightmaps)", "black"},
    {"unity_DynamicDirectionality", "dynamic directionality (texture; no lightmaps)", "black"},
    {"unity_DynamicNormal", "dynamic normals (texture; no lightmaps)", "black"},
    {"unity_ShadowMask", "baked shadow mask (texture; none)", "white: nothing occluded"},
    {"unity_ProbeVolumeParams", "light probe proxy volume: x = 0, off", "0"},
    {"unity_ProbeVolumeWorldToObject", "light probe proxy volume", "identity"},
    {"unity_ProbeVolumeSizeInv", "light probe proxy volume", "0"},
    {"unity_ProbeVolumeMin", "light probe proxy volume", "0"},
    {"unity_ProbeVolumeSH", "light probe proxy volume (3D texture)", "black: with unity_ProbeVolumeParams.x = 0 no shader reads it"},
};

std::string baseName(const char* tableName) {
  std::string name(tableName);
  return name.substr(0, name.find('['));
}

std::vector<double> vec(Vec3 v, double w) { return {v.x, v.y, v.z, w}; }

Mat4 flipZ() { return scene::scaling({1, 1, -1}); }

// Clip z' = w − z: the near plane at z = w, as Unity's reversed depth puts it.
Mat4 reverseClipDepth() {
  Mat4 r = Mat4::identity();
  r.at(2, 2) = -1;
  r.at(2, 3) = 1;
  return r;
}

// A shader built for reversed depth (UNITY_REVERSED_Z) gets every matrix that
// ends in clip space reversed; its pipeline flips the viewport's depth range
// back, so the depth buffer holds the same values as for any other draw.
void reverseProjections(PlannedDraw& draw) {
  for (const char* name : {"glstate_matrix_projection", "unity_MatrixVP", "glstate_matrix_mvp"})
    if (auto it = draw.matrices.find(name); it != draw.matrices.end()) it->second = reverseClipDepth() * it->second;
}

Vec3 inScene(const scene::Scene& s, Vec3 linear) {
  return s.colorSpace == scene::ColorSpace::Linear ? linear : scene::linearToSrgb(linear);
}

// Sky colours are linear radiance; the ambient colour is written as sRGB values.
Vec3 ambientLinear(const scene::Scene& s) { return scene::srgbToLinear(s.ambient.color) * s.ambient.intensity; }

Vec3 skyLinear(const scene::Scene& s, Vec3 colour) {
  return colour * (s.ambient.sky->exposure * s.ambient.intensity);
}

Vec3 probeLinear(const scene::Scene& s, Vec3 direction) {
  if (!s.ambient.sky) return ambientLinear(s);
  Vec3 sunDirection, sunColor;
  scene::skySun(s, sunDirection, sunColor);
  return scene::skyRadiance(*s.ambient.sky, direction, sunDirection, sunColor) * s.ambient.intensity;
}

// The mean over a Fibonacci sphere (docs/SCENE.md) of the probe's linear radiance.
Vec3 probeMean(const scene::Scene& s) {
  if (s.skybox) {  // the skybox's values are in the scene's colour space already
    const scene::ProbeSource source(s);
    constexpr int kSamples = 1024;
    Vec3 sum{0, 0, 0};
    for (int k = 0; k < kSamples; ++k) {
      const double z = 1 - (2.0 * k + 1) / kSamples, r = std::sqrt(1 - z * z), phi = k * scene::kPi * (3 - std::sqrt(5.0));
      sum = sum + source({r * std::cos(phi), r * std::sin(phi), z});
    }
    return s.colorSpace == scene::ColorSpace::Linear ? sum / kSamples : scene::srgbToLinear(sum / kSamples);
  }
  if (!s.ambient.sky) return ambientLinear(s);
  constexpr int kSamples = 1024;
  Vec3 sum{0, 0, 0};
  for (int k = 0; k < kSamples; ++k) {
    const double z = 1 - (2.0 * k + 1) / kSamples, r = std::sqrt(1 - z * z), phi = k * scene::kPi * (3 - std::sqrt(5.0));
    sum = sum + probeLinear(s, {r * std::cos(phi), r * std::sin(phi), z});
  }
  return sum / kSamples;
}

// Gribb–Hartmann planes of a world-to-clip matrix with Prism's clip space
// (x, y in [−w, w] with y down, z in [0, w]).
std::vector<double> clipPlanes(const Mat4& vp) {
  auto row = [&](int r) { return Vec4{vp.at(r, 0), vp.at(r, 1), vp.at(r, 2), vp.at(r, 3)}; };
  auto add = [](Vec4 a, Vec4 b, double sign) { return Vec4{a.x + sign * b.x, a.y + sign * b.y, a.z + sign * b.z, a.w + sign * b.w}; };
  const Vec4 w = row(3);
  const Vec4 planes[6] = {add(w, row(0), 1), add(w, row(0), -1),  // left, right
                          add(w, row(1), -1), add(w, row(1), 1),  // bottom (clip y = +w), top
                          row(2), add(w, row(2), -1)};            // near, far
  std::vector<double> out;
  for (const Vec4& p : planes) {
    const double length = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    out.insert(out.end(), {p.x / length, p.y / length, p.z / length, p.w / length});
  }
  return out;
}

Mat4 openGlProjection(const scene::Scene& s) {
  const scene::Camera& c = s.camera;
  if (c.orthographic) {
    const double h = c.orthographicSize, a = double(s.width) / s.height, n = c.nearPlane, far = c.farPlane;
    Mat4 p;
    p.at(0, 0) = 1 / (h * a);
    p.at(1, 1) = 1 / h;
    p.at(2, 2) = -2 / (far - n);
    p.at(2, 3) = -(far + n) / (far - n);
    p.at(3, 3) = 1;
    return p;
  }
  const double f = 1 / std::tan(c.fieldOfView * scene::kPi / 360), n = c.nearPlane, far = c.farPlane;
  Mat4 p;
  p.at(0, 0) = f / (double(s.width) / s.height);
  p.at(1, 1) = f;
  p.at(2, 2) = -(far + n) / (far - n);
  p.at(2, 3) = -2 * far * n / (far - n);
  p.at(3, 2) = -1;
  return p;
}

Mat4 cameraToWorld(const scene::Scene& s) { return scene::trs(s.camera.position, s.camera.rotation, {1, 1, 1}); }

// The vertex lights (unity_4LightPos*) in the legacy arrays, view space.
void legacyVertexLights(const Mat4& view, PlannedDraw& draw) {
  const std::vector<double> none;
  auto get = [&](const char* name) -> const std::vector<double>& {
    auto it = draw.values.find(name);
    return it == draw.values.end() ? none : it->second;
  };
  const std::vector<double>&x = get("unity_4LightPosX0"), &y = get("unity_4LightPosY0"), &z = get("unity_4LightPosZ0"),
  &atten = get("unity_4LightAtten0"), &colors = get("unity_LightColor");
  std::vector<double> position, attenuation, spot;
  for (size_t i = 0; i < 8; ++i) {
    const bool used = i < 4 && i < x.size() && i < y.size() && i < z.size() && i < atten.size() &&
                      i * 4 + 2 < colors.size() && (colors[i * 4] != 0 || colors[i * 4 + 1] != 0 || colors[i * 4 + 2] != 0);
    if (used) {
      const Vec3 p = scene::transformPoint(view, {x[i], y[i], z[i]});
      const double rangeSquared = atten[i] > 0 ? 25 / atten[i] : 0;
      position.insert(position.end(), {p.x, p.y, p.z, 1});
      attenuation.insert(attenuation.end(), {-1, 1, atten[i], rangeSquared});
    } else {
      position.insert(position.end(), {0, 0, 1, 0});
      attenuation.insert(attenuation.end(), {-1, 1, 0, 0});
    }
    spot.insert(spot.end(), {0, 0, 1, 0});
  }
  draw.values.emplace("unity_LightPosition", position);
  draw.values.emplace("unity_LightAtten", attenuation);
  draw.values.emplace("unity_SpotDirection", spot);
  for (size_t i = 0; i < 4; ++i) {
    const std::string name = "unity_LightColor" + std::to_string(i);
    if (i * 4 + 2 < colors.size()) draw.values.emplace(name, std::vector<double>{colors[i * 4], colors[i * 4 + 1], colors[i * 4 + 2]});
    else draw.values.emplace(name, std::vector<double>{0, 0, 0});
  }
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::set<std::string> textureProperties(const LoadedShader& shader) {
  std::set<std::string> names;
  for (const manifest::ShaderProperty& p : shader.properties)
    if (manifest::isTexture(p.type)) names.insert(p.name);
  return names;
}

}  // namespace

const std::vector<EngineUniform>& engineUniformTable() { return kTable; }

bool isEngineUniform(const std::string& name, const std::set<std::string>& textures) {
  for (const EngineUniform& u : kTable)
    if (baseName(u.name) == name && name.rfind("_X_", 0) != 0) return true;
  for (const char* suffix : {"_ST", "_TexelSize", "_HDR"})
    if (endsWith(name, suffix) && textures.count(name.substr(0, name.size() - std::string(suffix).size()))) return true;
  return false;
}


EngineUniformValues frameUniforms(const scene::Scene& s) {
  EngineUniformValues u;
  auto& v = u.values;
  auto& m = u.matrices;
  const scene::Camera& c = s.camera;
  const double n = c.nearPlane, f = c.farPlane, w = s.width, h = s.height;
  const Mat4 view = flipZ() * scene::cameraView(s);
  const Mat4 projection = scene::cameraProjection(s) * flipZ();
  m["glstate_matrix_projection"] = projection;
  m["unity_MatrixV"] = view;
  m["unity_MatrixInvV"] = scene::inverse(view);
  m["unity_MatrixVP"] = scene::cameraProjection(s) * scene::cameraView(s);
  m["unity_CameraProjection"] = openGlProjection(s);
  m["unity_CameraInvProjection"] = scene::inverse(openGlProjection(s));
  m["unity_WorldToCamera"] = scene::cameraView(s);
  m["unity_CameraToWorld"] = cameraToWorld(s);
  v["_WorldSpaceCameraPos"] = {c.position.x, c.position.y, c.position.z};
  v["_ProjectionParams"] = {1, n, f, 1 / f};
  v["_ScreenParams"] = {w, h, 1 + 1 / w, 1 + 1 / h};
  v["_ZBufferParams"] = {1 - f / n, f / n, (1 - f / n) / f, (f / n) / f};
  const double orthoSize = c.orthographic ? c.orthographicSize : 5;  // 5: Unity's default size
  v["unity_OrthoParams"] = {orthoSize * w / h, orthoSize, 0, c.orthographic ? 1.0 : 0.0};
  v["unity_CameraWorldClipPlanes"] = clipPlanes(m["unity_MatrixVP"]);
  v["unity_StereoEyeIndex"] = {0};

  const double t = s.time.seconds, dt = s.time.delta;
  v["_Time"] = {t / 20, t, 2 * t, 3 * t};
  v["_SinTime"] = {std::sin(t / 8), std::sin(t / 4), std::sin(t / 2), std::sin(t)};
  v["_CosTime"] = {std::cos(t / 8), std::cos(t / 4), std::cos(t / 2), std::cos(t)};
  v["unity_DeltaTime"] = {dt, 1 / dt, dt, 1 / dt};

  Vec3 sky = ambientLinear(s), equator = sky, ground = sky;
  if (s.ambient.sky) {
    sky = skyLinear(s, s.ambient.sky->zenith);
    equator = skyLinear(s, s.ambient.sky->horizon);
    ground = skyLinear(s, s.ambient.sky->ground);
  }
  v["unity_AmbientSky"] = vec(inScene(s, sky), 1);
  v["unity_AmbientEquator"] = vec(inScene(s, equator), 1);
  v["unity_AmbientGround"] = vec(inScene(s, ground), 1);
  v["glstate_lightmodel_ambient"] = vec(inScene(s, sky) * 0.5, 0.5);
  v["unity_IndirectSpecColor"] = vec(inScene(s, probeMean(s)), 1);
  v["unity_OcclusionMaskSelector"] = {0, 0, 0, 0};
  v["unity_ProbesOcclusion"] = {1, 1, 1, 1};

  if (s.colorSpace == scene::ColorSpace::Linear) {
    v["unity_ColorSpaceGrey"] = {0.214041144, 0.214041144, 0.214041144, 0.5};
    v["unity_ColorSpaceDouble"] = {4.59479380, 4.59479380, 4.59479380, 2.0};
    v["unity_ColorSpaceDielectricSpec"] = {0.04, 0.04, 0.04, 1 - 0.04};
    v["unity_ColorSpaceLuminance"] = {0.0396819152, 0.458021790, 0.00609653955, 1.0};
  } else {
    v["unity_ColorSpaceGrey"] = {0.5, 0.5, 0.5, 0.5};
    v["unity_ColorSpaceDouble"] = {2, 2, 2, 2};
    v["unity_ColorSpaceDielectricSpec"] = {0.220916301, 0.220916301, 0.220916301, 1 - 0.220916301};
    v["unity_ColorSpaceLuminance"] = {0.22, 0.707, 0.071, 0.0};
  }

  const scene::Fog& fog = s.fog;
  const Vec3 fogColor = s.colorSpace == scene::ColorSpace::Linear
                            ? scene::srgbToLinear(Vec3{fog.color.x, fog.color.y, fog.color.z})
                            : Vec3{fog.color.x, fog.color.y, fog.color.z};
  v["unity_FogColor"] = vec(fogColor, fog.color.w);
  const double ln2 = std::log(2.0);
  v["unity_FogParams"] = {fog.density / std::sqrt(ln2), fog.density / ln2, -1 / (fog.end - fog.start),
                          fog.end / (fog.end - fog.start)};

  for (const char* probe : {"unity_SpecCube0", "unity_SpecCube1"}) {
    const std::string p = probe;
    v[p + "_HDR"] = {1, 1, 0, 0};
    v[p + "_BoxMin"] = {-kUnboundedBox, -kUnboundedBox, -kUnboundedBox, 1};
    v[p + "_BoxMax"] = {kUnboundedBox, kUnboundedBox, kUnboundedBox, 1};
    v[p + "_ProbePosition"] = {0, 0, 0, 0};
  }

  v["_LightShadowData"] = {1, 1, 0, 1};
  for (const char* zero : {"unity_ShadowFadeCenterAndType", "unity_ShadowSplitSqRadii", "unity_LightShadowBias",
                           "_LightSplitsNear", "_LightSplitsFar", "unity_ShadowColor", "_LightProjectionParams",
                           "unity_ProbeVolumeParams", "unity_ProbeVolumeSizeInv", "unity_ProbeVolumeMin"})
    v[zero] = {0, 0, 0, 0};
  v["unity_ShadowSplitSpheres"] = std::vector<double>(16, 0);
  for (const char* st : {"unity_LightmapST", "unity_DynamicLightmapST", "unity_Lightmap_HDR", "unity_DynamicLightmap_HDR"})
    v[st] = {1, 1, 0, 0};
  m["unity_ProbeVolumeWorldToObject"] = Mat4::identity();
  return u;
}

EngineUniformValues objectUniforms(const scene::Scene& s, const Mat4& world) {
  EngineUniformValues u;
  const Mat4 modelView = flipZ() * scene::cameraView(s) * world;
  u.matrices["glstate_matrix_mvp"] = scene::cameraProjection(s) * scene::cameraView(s) * world;
  u.matrices["glstate_matrix_modelview0"] = modelView;
  u.matrices["glstate_matrix_invtrans_modelview0"] = scene::transpose(scene::inverse(modelView));
  u.matrices["glstate_matrix_transpose_modelview0"] = scene::transpose(modelView);
  u.values["unity_WorldTransformParams"] = {0, 0, 0, scene::mirrors(world) ? -1.0 : 1.0};
  u.values["unity_LODFade"] = {1, 1, 0, 0};
  return u;
}


std::pair<int, int> TextureSizes::size(const TextureSource& t) {
  if (t.kind != TextureSource::Kind::File && t.kind != TextureSource::Kind::Default) return {1, 1};
  const std::string key = (t.kind == TextureSource::Kind::File ? "file:" : "default:") + t.name;
  if (auto it = sizes_.find(key); it != sizes_.end()) return it->second;
  std::pair<int, int> size{1, 1};
  if (t.kind == TextureSource::Kind::Default) {
    if (const auto image = scene::defaultTexture(t.name)) size = {image->width, image->height};
  } else {
    DiagnosticList ignored;  // the texture cache reports an unreadable file when it binds it
    if (const auto header = scene::pngSize(t.name, ignored)) size = {header->width, header->height};
  }
  return sizes_[key] = size;
}

std::vector<UnknownUniform> completeEngineUniforms(const scene::Scene& s, const EngineUniformValues& frame,
                                                   TextureSizes& sizes, PlannedDraw& draw) {
  std::vector<UnknownUniform> unknown;
  if (!draw.loaded || !draw.pass || draw.variant >= draw.pass->variants.size()) return unknown;
  const manifest::Variant& variant = draw.pass->variants[draw.variant];
  const std::set<std::string> textures = textureProperties(*draw.loaded);
  const EngineUniformValues object = objectUniforms(s, draw.matrices.count("unity_ObjectToWorld")
                                                           ? draw.matrices.at("unity_ObjectToWorld")
                                                           : Mat4::identity());
  bool legacyLightsDone = false;
  auto isSet = [&](const std::string& name) { return draw.values.count(name) || draw.matrices.count(name); };
  auto fill = [&](const std::string& name) {
    if (isSet(name)) return true;
    for (const EngineUniformValues* table : {&object, &frame}) {
      if (auto it = table->values.find(name); it != table->values.end()) {
        draw.values.emplace(name, it->second);
        return true;
      }
      if (auto it = table->matrices.find(name); it != table->matrices.end()) {
        draw.matrices.emplace(name, it->second);
        return true;
      }
    }
    if (name.rfind("unity_Light", 0) == 0 || name == "unity_SpotDirection") {
      if (!legacyLightsDone) legacyVertexLights(frame.matrices.at("unity_MatrixV"), draw);
      legacyLightsDone = true;
      if (isSet(name)) return true;
    }
    if (name == "_LightPositionRange") {
      std::vector<double> value{0, 0, 0, 0};
      if (draw.light) {
        const scene::Light& light = s.lights[draw.light->light];
        if (light.type != scene::LightType::Directional)
          value = {light.position.x, light.position.y, light.position.z, 1 / light.range};
      }
      draw.values.emplace(name, value);
      return true;
    }
    if (name == "unity_WorldToLight" || name == "unity_WorldToShadow") return true;  // 0: no pixel light, no shadows
    if (endsWith(name, "_ST") && textures.count(name.substr(0, name.size() - 3))) {
      draw.values.emplace(name, std::vector<double>{1, 1, 0, 0});
      return true;
    }
    if (endsWith(name, "_HDR") && textures.count(name.substr(0, name.size() - 4))) {
      draw.values.emplace(name, std::vector<double>{1, 1, 0, 0});
      return true;
    }
    if (endsWith(name, "_TexelSize")) {
      const std::string texture = name.substr(0, name.size() - 10);
      auto bound = draw.textures.find(texture);
      if (textures.count(texture) && bound != draw.textures.end()) {
        const auto [width, height] = sizes.size(bound->second);
        draw.values.emplace(name, std::vector<double>{1.0 / width, 1.0 / height, double(width), double(height)});
        return true;
      }
    }
    return false;
  };
  // Declared names in stage order, each once, and whether any stage reads it.
  std::vector<std::pair<std::string, bool>> declared;  // (name, texture)
  std::set<std::string> seen, read;
  for (const std::string* hash : {&variant.vertexBlob, &variant.fragmentBlob}) {
    auto blob = draw.loaded->blobs.find(*hash);
    if (hash->empty() || blob == draw.loaded->blobs.end()) continue;
    read.insert(blob->second.reads.begin(), blob->second.reads.end());
    for (const UniformBuffer& block : blob->second.reflection.uniformBuffers)
      for (const BufferMember& member : block.members)
        if (seen.insert(member.name).second) declared.push_back({member.name, false});
    for (const TextureBinding& texture : blob->second.reflection.textures)
      if (seen.insert(texture.name).second) declared.push_back({texture.name, true});
  }
  for (const auto& [name, texture] : declared) {
    if (!texture) {
      if (!fill(name) && read.count(name)) unknown.push_back({name, false});
      continue;
    }
    if (draw.textures.count(name)) continue;
    if (name == "unity_SpecCube0" || name == "unity_SpecCube1")
      draw.textures[name] = {TextureSource::Kind::ReflectionProbe, "", 0, false};
    else if (name == "_ShadowMapTexture" || name == "unity_ShadowMask")
      draw.textures[name] = {TextureSource::Kind::Default, "white", 0, false};
    else if (name.rfind("unity_Lightmap", 0) == 0 || name.rfind("unity_Dynamic", 0) == 0 || name == "unity_ProbeVolumeSH")
      draw.textures[name] = {TextureSource::Kind::Default, "black", 0, false};
    else if (name != "_LightTexture0" && name != "_LightTextureB0" && read.count(name))
      unknown.push_back({name, true});
  }
  if (draw.loaded->reversedClipDepth) reverseProjections(draw);
  return unknown;
}

std::string unknownUniformWarning(const std::string& shaderName, const UnknownUniform& uniform) {
  return "shader '" + shaderName + "' reads " + (uniform.texture ? "texture '" : "uniform '") + uniform.name +
         "', which is neither a material property nor set by the engine (docs/UNITY.md): " +
         (uniform.texture ? "it samples the default gray texture" : "it stays 0");
}

}  // namespace prism::runtime
