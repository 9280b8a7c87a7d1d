#include "prism/reference/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "prism/scene/color_space.h"
#include "prism/reference/falloff.h"
#include "prism/reference/fog.h"
#include "prism/reference/legacy_lighting.h"
#include "prism/reference/light_source.h"
#include "prism/reference/object_lighting.h"
#include "prism/reference/sky.h"
#include "prism/reference/reflection_probe.h"
#include "prism/reference/standard_brdf.h"
#include "prism/reference/unity_standard.h"
#include "prism/reference/unlit_model.h"
#include "prism/reference/vertex_lit.h"
#include "prism/scene/mesh.h"
#include "prism/scene/scene_geometry.h"
#include "prism/scene/skybox.h"
#include "prism/scene/unity_textures.h"
#include "prism/scene/sampling.h"

namespace prism::reference {
namespace {

using scene::Mat4;
using scene::Vec3;
using scene::Vec4;

// What the vertex programs pass on.
struct VertexOutput {
  Vec4 clip;
  Vec3 world, normal;
  Vec3 vertexLight;  // the tutorial: Shade4PointLights; Unity Standard and legacy: ShadeSHPerVertex's ambient
  Vec3 tangent, binormal;  // the legacy surface shaders' tangent frame (with `normal`)
  Vec4 color{1, 1, 1, 1};  // the vertex colour
  Vec3 litPrimary, litSpecular;  // the vertex-lit colours
  double fog = 0;  // the fog factor (per vertex) or clip-space z (per pixel)
  double u = 0, v = 0;  // uv0 with _MainTex_ST
  double rawU = 0, rawV = 0;  // uv0
};

// What a fragment program returns; `clipped` when it discards.
struct Shaded {
  Vec3 color;
  double alpha = 1;
  bool clipped = false;
};

Vec4 weighted(const std::array<Vec4, 3>& c, const double* w) {
  return {c[0].x * w[0] + c[1].x * w[1] + c[2].x * w[2], c[0].y * w[0] + c[1].y * w[1] + c[2].y * w[2],
          c[0].z * w[0] + c[1].z * w[1] + c[2].z * w[2], c[0].w * w[0] + c[1].w * w[1] + c[2].w * w[2]};
}

// The vertex colours a mesh carries (the object's tint included); white where it has none.
Vec4 vertexColorOf(const scene::Mesh& mesh, size_t i) { return i < mesh.colors.size() ? mesh.colors[i] : Vec4{1, 1, 1, 1}; }

double factor(BlendFactor f, Vec3 src, double srcAlpha, Vec3 dst, int channel) {
  const double s = channel == 0 ? src.x : channel == 1 ? src.y : src.z;
  const double d = channel == 0 ? dst.x : channel == 1 ? dst.y : dst.z;
  switch (f) {
    case BlendFactor::Zero: return 0;
    case BlendFactor::One: return 1;
    case BlendFactor::SrcAlpha: return srcAlpha;
    case BlendFactor::OneMinusSrcAlpha: return 1 - srcAlpha;
    case BlendFactor::SrcColor: return s;
    case BlendFactor::OneMinusSrcColor: return 1 - s;
    case BlendFactor::DstColor: return d;
    case BlendFactor::OneMinusDstColor: return 1 - d;
  }
  return 1;
}

// src·F_src + dst·F_dst per channel (BlendOp Add).
Vec3 blended(const BlendState& b, Vec3 src, double srcAlpha, Vec3 dst) {
  if (!b.enabled) return src;
  double out[3];
  const double sv[3] = {src.x, src.y, src.z}, dv[3] = {dst.x, dst.y, dst.z};
  for (int k = 0; k < 3; ++k)
    out[k] = sv[k] * factor(b.src, src, srcAlpha, dst, k) + dv[k] * factor(b.dst, src, srcAlpha, dst, k);
  return {out[0], out[1], out[2]};
}

// Triangles joined by shared vertices form one smooth surface (union-find).
std::vector<int32_t> smoothSurfaces(const scene::Mesh& mesh) {
  std::vector<size_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 1; k < 3; ++k) parent[root(mesh.indices[t + k])] = root(mesh.indices[t]);
  std::vector<int32_t> surface(mesh.indices.size() / 3);
  for (size_t t = 0; t < surface.size(); ++t) surface[t] = static_cast<int32_t>(root(mesh.indices[t * 3]));
  return surface;
}

bool depthPasses(DepthTest test, double incoming, double stored) {
  switch (test) {
    case DepthTest::Never: return false;
    case DepthTest::Less: return incoming < stored;
    case DepthTest::Equal: return incoming == stored;
    case DepthTest::LessEqual: return incoming <= stored;
    case DepthTest::Greater: return incoming > stored;
    case DepthTest::NotEqual: return incoming != stored;
    case DepthTest::GreaterEqual: return incoming >= stored;
    case DepthTest::Always: return true;
  }
  return true;
}

double determinant3(const Mat4& m) {
  return m.at(0, 0) * (m.at(1, 1) * m.at(2, 2) - m.at(1, 2) * m.at(2, 1)) -
         m.at(0, 1) * (m.at(1, 0) * m.at(2, 2) - m.at(1, 2) * m.at(2, 0)) +
         m.at(0, 2) * (m.at(1, 0) * m.at(2, 1) - m.at(1, 1) * m.at(2, 0));
}

// The BRDF's surface and view; no light yet.
BrdfInputs brdfInputs(Vec3 diffuse, Vec3 specular, double oneMinusReflectivity, double smoothness, Vec3 normal,
                      Vec3 view) {
  BrdfInputs b;
  b.diffuse = diffuse;
  b.specular = specular;
  b.oneMinusReflectivity = oneMinusReflectivity;
  b.smoothness = smoothness;
  b.normal = normal;
  b.view = view;
  return b;
}

Vec3 clamp0(Vec3 c) { return {std::max(0.0, c.x), std::max(0.0, c.y), std::max(0.0, c.z)}; }

struct ReferenceSkybox {
  scene::SkyboxShader shader;
  scene::SkyboxTextures textures;
};

class ReferenceFrame {
 public:
  ReferenceFrame(const scene::Scene& scene, const ReferenceOptions& options, const std::vector<LightSource>& lights,
                 const std::vector<int>& lightSlot, const ReferenceProbe* probe, const ReferenceSkybox* skybox)
      : scene_(scene), options_(options), lights_(lights), lightSlot_(lightSlot), probe_(probe), skybox_(skybox),
        falloff_(options.lighting.falloffLookup, options.lighting.falloffTableSize),
        gamma_(scene.colorSpace == scene::ColorSpace::Gamma) {
    const Mat4 cameraInverse = scene::cameraView(scene);
    viewProjection_ = scene::cameraProjection(scene) * cameraInverse;
    // unity_MatrixV: right-handed view space, the camera looking down −Z.
    Mat4 flipZ = Mat4::identity();
    flipZ.at(2, 2) = -1;
    worldToView_ = flipZ * cameraInverse;
    image_.width = scene.width;
    image_.height = scene.height;
    image_.colorSpace = scene.colorSpace;
    const size_t pixels = static_cast<size_t>(scene.width) * scene.height;
    Coverage& c = image_.coverage;
    c.width = scene.width;
    c.height = scene.height;
    c.object.assign(pixels, -1);
    c.surface.assign(pixels, -1);
    c.triangle.assign(pixels, -1);
    c.depth.assign(pixels, 1.0);
    c.runnerUpDepth.assign(pixels, 1.0);
    depth_.assign(pixels, 1.0);
    clearBackground();
  }

  void drawObject(size_t index, const scene::Mesh& mesh, const ReferenceMaterial& material);
  ReferenceImage take() { return std::move(image_); }

 private:
  void clearBackground();
  // Keeps the nearest depth of the surfaces other than the one seen, for depth ties.
  void noteCompetitor(size_t pixel, int32_t object, int32_t surface, double depth);
  Vec3 shade(const VertexOutput& in, const StandardMaterial& material, const ObjectLightingPlan& plan,
             const PixelLightRole* light, bool basePass) const;
  Shaded shadeUnityStandard(const VertexOutput& in, const ReferenceMaterial& material, const PixelLightRole* light,
                            bool basePass) const;
  Shaded shadeLegacy(const VertexOutput& in, const ReferenceMaterial& material, const PixelLightRole* light,
                     bool basePass) const;
  // A material texture's bilinear sample, moved by options_.texelShift.
  Vec4 materialTexel(const scene::Image& image, double u, double v) const {
    const double du = image.width > 0 ? options_.texelShift[0] / image.width : 0;
    const double dv = image.height > 0 ? options_.texelShift[1] / image.height : 0;
    return scene::sampleBilinear(image, u + du, v + dv, true);
  }
  // The pixel light's colour (× attenuation) and direction at a point; colour 0 without one.
  void pixelLight(const PixelLightRole* role, Vec3 world, Vec3& direction, Vec3& color) const;

  const scene::Scene& scene_;
  const ReferenceOptions& options_;
  const std::vector<LightSource>& lights_;
  const std::vector<int>& lightSlot_;  // scene light index -> index into lights_ (or -1)
  const ReferenceProbe* probe_;        // unity_SpecCube0; null when no object reads it
  const ReferenceSkybox* skybox_;      // the scene's skybox; null: the clear colour or the procedural sky
  Falloff falloff_;
  bool gamma_;
  Mat4 viewProjection_, worldToView_;
  ReferenceImage image_;
  std::vector<double> depth_;
  const ShLighting* planSh_ = nullptr;  // the object being drawn's
};

void ReferenceFrame::clearBackground() {
  const size_t pixels = static_cast<size_t>(image_.width) * image_.height;
  const Mat4 inverse = scene::inverse(viewProjection_);
  // The view ray through a pixel's centre, from the near to the far plane.
  auto viewRay = [&](int x, int y) {
    const double nx = (x + 0.5) / image_.width * 2 - 1, ny = (y + 0.5) / image_.height * 2 - 1;
    const Vec4 nearPoint = inverse * Vec4{nx, ny, 0, 1}, farPoint = inverse * Vec4{nx, ny, 1, 1};
    const Vec3 a{nearPoint.x / nearPoint.w, nearPoint.y / nearPoint.w, nearPoint.z / nearPoint.w};
    const Vec3 b{farPoint.x / farPoint.w, farPoint.y / farPoint.w, farPoint.z / farPoint.w};
    return scene::normalize(b - a);
  };
  if (skybox_) {
    // Skybox/Cubemap and 6 Sided: what the shader writes along the ray (skybox.h).
    image_.color.resize(pixels);
    for (int y = 0; y < image_.height; ++y)
      for (int x = 0; x < image_.width; ++x)
        image_.color[static_cast<size_t>(y) * image_.width + x] =
            scene::skyboxRadiance(scene_, *scene_.skybox, skybox_->shader, skybox_->textures, viewRay(x, y));
    return;
  }
  if (!scene_.ambient.sky) {
    const Vec4 bg = scene_.camera.background;
    const Vec3 clear = gamma_ ? Vec3{bg.x, bg.y, bg.z} : srgbToLinear(Vec3{bg.x, bg.y, bg.z});
    image_.color.assign(pixels, clear);
    return;
  }
  // The sky along the view ray through each pixel centre.
  image_.color.resize(pixels);
  const SkySun sun = skySunOf(scene_);
  for (int y = 0; y < image_.height; ++y)
    for (int x = 0; x < image_.width; ++x) {
      const Vec3 radiance = skyRadianceAlong(*scene_.ambient.sky, viewRay(x, y), sun) * scene_.ambient.intensity;
      image_.color[static_cast<size_t>(y) * image_.width + x] = gamma_ ? linearToSrgb(radiance) : radiance;
    }
}

void ReferenceFrame::noteCompetitor(size_t p, int32_t object, int32_t surface, double depth) {
  Coverage& c = image_.coverage;
  const bool sameSurface = c.object[p] == object && c.surface[p] == surface;
  if (depth < c.depth[p]) {
    // The fragment becomes the nearest: the surface seen so far is a competitor.
    if (!sameSurface && c.object[p] >= 0) c.runnerUpDepth[p] = std::min(c.runnerUpDepth[p], c.depth[p]);
  } else if (!sameSurface) {
    c.runnerUpDepth[p] = std::min(c.runnerUpDepth[p], depth);
  }
}

Vec3 ReferenceFrame::shade(const VertexOutput& in, const StandardMaterial& material, const ObjectLightingPlan& plan,
                           const PixelLightRole* role, bool basePass) const {
  const Vec3 n = scene::normalize(in.normal);
  const Vec4 texel = materialTexel(material.albedo, in.u, in.v);
  const Vec3 albedo = Vec3{texel.x, texel.y, texel.z} * material.tint;
  const MetallicSurface surface = diffuseAndSpecularFromMetallic(albedo, material.metallic, gamma_);

  BrdfInputs b = brdfInputs(surface.diffuse, surface.specular, surface.oneMinusReflectivity, material.smoothness, n,
                            scene::normalize(scene_.camera.position - in.world));
  pixelLight(role, in.world, b.lightDirection, b.lightColor);
  b.lightNdotL = std::clamp(scene::dot(n, b.lightDirection), 0.0, 1.0);
  if (basePass) b.indirectDiffuse = (plan.vertex.empty() ? Vec3{} : in.vertexLight) + clamp0(shadeSh9(plan.sh, n, gamma_));
  return brdfPbs(b, gamma_);
}

void ReferenceFrame::pixelLight(const PixelLightRole* role, Vec3 world, Vec3& direction, Vec3& color) const {
  direction = {0, 0, 1};  // no light: colour 0, any direction
  color = {};
  if (!role) return;
  const LightAtPoint at = lights_[lightSlot_[role->light]].at(world, falloff_);
  direction = at.direction;
  color = shaderLightColor(scene_, scene_.lights[role->light], role->weight) * at.attenuation;
}

// fragForwardBaseInternal / fragForwardAddInternal of UnityStandardCore.cginc 5.4.
Shaded ReferenceFrame::shadeUnityStandard(const VertexOutput& in, const ReferenceMaterial& material,
                                          const PixelLightRole* role, bool basePass) const {
  const UnityMaterial& m = material.unity;
  const Vec4 texel = materialTexel(m.mainTex, in.u, in.v);
  const StandardSurface surface =
      standardSurface(m, texel, material.model == ShadingModel::UnityStandardSpecular, gamma_);
  Shaded out;
  out.clipped = surface.clipped;
  out.alpha = surface.alpha;
  const Vec3 n = scene::normalize(in.normal);
  const Vec3 eye = scene::normalize(in.world - scene_.camera.position);

  BrdfInputs b = brdfInputs(surface.diffuse, surface.specular, surface.oneMinusReflectivity, surface.smoothness, n, -eye);
  pixelLight(role, in.world, b.lightDirection, b.lightColor);
  b.lightNdotL = std::max(0.0, scene::dot(n, b.lightDirection));  // LambertTerm
  if (basePass) {
    // ShadeSHPerPixel: the vertex's L2 (and vertex lights) plus L0/L1, clamped, then gamma-encoded.
    Vec3 ambient = clamp0(in.vertexLight + planSh_->evaluateL0L1(n));
    if (gamma_) ambient = unityLinearToGamma(ambient);
    b.indirectDiffuse = ambient;  // × occlusion 1 (the white _OcclusionMap)
    const Vec3 reflected = eye - n * (2 * scene::dot(n, eye));
    b.indirectSpecular = probe_->sample(reflected, glossyEnvironmentLod(surface.smoothness));
  }
  out.color = brdf1Unity54(b, gamma_);
  return out;
}

// The ForwardBase and ForwardAdd passes Unity 5.4's surface shader compiler
// writes for a Lambert or BlinnPhong surf: the surf function, the lighting
// function of the GI form, the emission in ForwardBase.
Shaded ReferenceFrame::shadeLegacy(const VertexOutput& in, const ReferenceMaterial& material, const PixelLightRole* role,
                                   bool basePass) const {
  const UnityMaterial& m = material.unity;
  auto sample = [&](const scene::Image& image, const std::array<double, 4>& st) {
    return materialTexel(image, in.rawU * st[0] + st[2], in.rawV * st[1] + st[3]);
  };
  LegacyTexels texels;
  texels.main = materialTexel(m.mainTex, in.u, in.v);
  if (material.legacy.bumped) texels.bump = sample(m.bumpMap, m.bumpTiling);
  if (material.legacy.selfIllumin) texels.illum = sample(m.illum, m.illumTiling);
  const SurfaceOutput s = legacySurface(material.legacy, m, texels, {in.tangent, in.binormal, in.normal});
  Shaded out;
  out.clipped = material.legacy.cutout && s.alpha - m.cutoff < 0;
  out.alpha = material.legacy.alphaBlended ? s.alpha : 1;
  Vec3 lightDirection, lightColor;
  pixelLight(role, in.world, lightDirection, lightColor);
  const Vec3 indirect = basePass ? legacyPixelAmbient(material.sh, *planSh_, s.normal, in.vertexLight, gamma_) : Vec3{};
  const LegacyModel model = material.model == ShadingModel::BlinnPhong ? LegacyModel::BlinnPhong : LegacyModel::Lambert;
  out.color = legacyLighting(model, s, scene::normalize(scene_.camera.position - in.world), lightDirection, lightColor,
                             indirect, m.specColor);
  if (basePass) out.color = out.color + s.emission;
  return out;
}

void ReferenceFrame::drawObject(size_t index, const scene::Mesh& mesh, const ReferenceMaterial& material) {
  const scene::Object& object = scene_.objects[index];
  const Mat4 world = object.localToWorld();
  const Mat4 normalMatrix = scene::transpose(scene::inverse(world));
  const scene::Bounds bounds = transformBounds(meshBounds(mesh), world);
  const ShadingModel model = material.model;
  const bool unityStandard = model == ShadingModel::UnityStandard || model == ShadingModel::UnityStandardSpecular;
  const bool legacy = model == ShadingModel::Lambert || model == ShadingModel::BlinnPhong;
  // The tangent every mesh vertex carries (runtime/vertex_layout.cpp), in world space; its w times
  // unity_WorldTransformParams.w signs the binormal.
  const Vec3 worldTangent = scene::normalize(scene::transformDirection(world, {1, 0, 0}));
  const double tangentSign = determinant3(world) < 0 ? -1 : 1;
  const ObjectLightingPlan plan = planObjectLighting(scene_, bounds.center, bounds.extents, options_.lighting);
  planSh_ = &plan.sh;
  std::vector<VertexLitLight> vertexLit;
  Vec3 lightModelAmbient;
  if (model == ShadingModel::VertexLit) {
    vertexLit = vertexLitLights(scene_, bounds.center, bounds.extents, worldToView_);
    // UNITY_LIGHTMODEL_AMBIENT: the ambient colour (a sky's zenith) × intensity, in the scene's colour space.
    const Vec3 a = scene_.ambient.sky ? scene_.ambient.sky->zenith * (scene_.ambient.sky->exposure * scene_.ambient.intensity)
                                      : srgbToLinear(scene_.ambient.color) * scene_.ambient.intensity;
    lightModelAmbient = gamma_ ? linearToSrgb(a) : a;
  }
  const std::array<double, 4>& tiling = model == ShadingModel::Tutorial ? material.tutorial.albedoTiling
                                                                         : material.unity.mainTexTiling;

  std::vector<VertexOutput> vertices(mesh.positions.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    VertexOutput& o = vertices[i];
    o.world = scene::transformPoint(world, mesh.positions[i]);
    o.clip = viewProjection_ * Vec4{o.world.x, o.world.y, o.world.z, 1};
    o.normal = scene::normalize(scene::transformDirection(normalMatrix, mesh.normals[i]));
    o.rawU = mesh.uvs[i][0];
    o.rawV = mesh.uvs[i][1];
    o.u = o.rawU * tiling[0] + tiling[2];
    o.v = o.rawV * tiling[1] + tiling[3];
    o.color = vertexColorOf(mesh, i);
    o.fog = material.fogPerVertex ? unityFogFactor(scene_.fog, o.clip.z) : o.clip.z;
    if (model == ShadingModel::Tutorial && !plan.vertex.empty())
      o.vertexLight = shadeFourPointLights(plan.vertex, o.world, o.normal);
    if (unityStandard) {
      // VertexGIForward + ShadeSHPerVertex: vertex lights, to linear in gamma space, plus L2.
      Vec3 ambient = plan.vertex.empty() ? Vec3{} : shadeFourPointLights(plan.vertex, o.world, o.normal);
      if (gamma_) ambient = unityGammaToLinear(ambient);
      o.vertexLight = ambient + plan.sh.evaluateL2(o.normal);
    }
    if (legacy) {
      const Vec3 vertexLights = plan.vertex.empty() ? Vec3{} : shadeFourPointLights(plan.vertex, o.world, o.normal);
      o.vertexLight = legacyVertexAmbient(material.sh, plan.sh, o.normal, vertexLights, gamma_);
      o.tangent = worldTangent;
      o.binormal = scene::cross(o.normal, worldTangent) * tangentSign;
    }
    if (model == ShadingModel::VertexLit) {
      const Vec4 p = worldToView_ * Vec4{o.world.x, o.world.y, o.world.z, 1};
      const Vec3 viewNormal = scene::normalize(scene::transformDirection(worldToView_, o.normal));
      const VertexLitColors c = shadeVertexLit(vertexLit, lightModelAmbient, {p.x, p.y, p.z}, viewNormal, material.unity);
      o.litPrimary = c.primary;
      o.litSpecular = c.specular;
    }
  }
  const std::vector<int32_t> surfaces = smoothSurfaces(mesh);
  const bool mirrored = determinant3(world) < 0;

  auto shadeFragment = [&](const VertexOutput& in, const PixelLightRole* light, bool basePass) -> Shaded {
    switch (model) {
      case ShadingModel::Tutorial: return {shade(in, material.tutorial, plan, light, basePass), 1, false};
      case ShadingModel::UnityStandard:
      case ShadingModel::UnityStandardSpecular: return shadeUnityStandard(in, material, light, basePass);
      case ShadingModel::Lambert:
      case ShadingModel::BlinnPhong: return shadeLegacy(in, material, light, basePass);
      case ShadingModel::Unlit: {
        const Vec4 texel = materialTexel(material.unity.mainTex, in.u, in.v);
        const UnlitFragment f = shadeUnlit(material.unlit, material.unity, texel, in.color);
        return {{f.color.x, f.color.y, f.color.z}, f.color.w, f.clipped};
      }
      case ShadingModel::VertexLit: {
        const Vec4 texel = materialTexel(material.unity.mainTex, in.u, in.v);
        return {vertexLitFragment(texel, {in.litPrimary, in.litSpecular}), 1, false};
      }
    }
    return {};
  };

  // UNITY_APPLY_FOG: towards the fog colour, in additive passes towards black.
  const bool fogged = material.fog && scene_.fog.enabled;
  const Vec3 fogColor = unityFogColor(scene_);
  auto drawPass = [&](const PassState& state, const BlendState& blend, const PixelLightRole* light, bool basePass) {
    const RasterState raster{state.cull, !mirrored, options_.subpixelBits, options_.attributeOffset};
    const bool recordsCoverage = !state.additive;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const VertexOutput* v[3] = {&vertices[mesh.indices[t]], &vertices[mesh.indices[t + 1]],
                                  &vertices[mesh.indices[t + 2]]};
      rasterizeTriangle({v[0]->clip, v[1]->clip, v[2]->clip}, image_.width, image_.height, raster,
                        [&](const Fragment& f) {
                          const size_t p = static_cast<size_t>(f.y) * image_.width + f.x;
                          if (recordsCoverage) noteCompetitor(p, static_cast<int32_t>(index), surfaces[t / 3], f.depth);
                          if (!depthPasses(state.zTest, f.depth, depth_[p])) return;
                          VertexOutput in;
                          const double* w = f.weights.data();
                          in.world = v[0]->world * w[0] + v[1]->world * w[1] + v[2]->world * w[2];
                          in.normal = v[0]->normal * w[0] + v[1]->normal * w[1] + v[2]->normal * w[2];
                          in.vertexLight = v[0]->vertexLight * w[0] + v[1]->vertexLight * w[1] + v[2]->vertexLight * w[2];
                          in.tangent = v[0]->tangent * w[0] + v[1]->tangent * w[1] + v[2]->tangent * w[2];
                          in.binormal = v[0]->binormal * w[0] + v[1]->binormal * w[1] + v[2]->binormal * w[2];
                          in.color = weighted({v[0]->color, v[1]->color, v[2]->color}, w);
                          in.litPrimary = v[0]->litPrimary * w[0] + v[1]->litPrimary * w[1] + v[2]->litPrimary * w[2];
                          in.litSpecular = v[0]->litSpecular * w[0] + v[1]->litSpecular * w[1] + v[2]->litSpecular * w[2];
                          in.fog = v[0]->fog * w[0] + v[1]->fog * w[1] + v[2]->fog * w[2];
                          in.u = v[0]->u * w[0] + v[1]->u * w[1] + v[2]->u * w[2];
                          in.v = v[0]->v * w[0] + v[1]->v * w[1] + v[2]->v * w[2];
                          in.rawU = v[0]->rawU * w[0] + v[1]->rawU * w[1] + v[2]->rawU * w[2];
                          in.rawV = v[0]->rawV * w[0] + v[1]->rawV * w[1] + v[2]->rawV * w[2];
                          Shaded c = shadeFragment(in, light, basePass);
                          if (c.clipped) return;
                          if (fogged)
                            c.color = applyFog(c.color, basePass && !material.unlit.fogToBlack ? fogColor : Vec3{},
                                               material.fogPerVertex ? in.fog : unityFogFactor(scene_.fog, in.fog));
                          if (state.zWrite) depth_[p] = f.depth;
                          image_.color[p] = blended(blend, c.color, c.alpha, image_.color[p]);
                          if (recordsCoverage) {
                            Coverage& cov = image_.coverage;
                            cov.object[p] = static_cast<int32_t>(index);
                            cov.surface[p] = surfaces[t / 3];
                            cov.triangle[p] = static_cast<int32_t>(t / 3);
                            cov.depth[p] = f.depth;
                          }
                        });
    }
  };
  PassState base = options_.basePass;
  base.zWrite = base.zWrite && material.zWrite;
  if (model != ShadingModel::Tutorial) base.cull = material.cull;
  if (model == ShadingModel::Unlit || model == ShadingModel::VertexLit) {
    drawPass(base, material.blend, nullptr, true);
    return;
  }
  const BlendState additive{true, material.blend.enabled ? material.blend.src : BlendFactor::One, BlendFactor::One};
  drawPass(base, material.blend, plan.main ? &*plan.main : nullptr, true);
  for (const PixelLightRole& light : plan.additive) drawPass(options_.addPass, additive, &light, false);
}

}  // namespace

bool referenceDrawsSkybox(scene::SkyboxShader shader) {
  return shader == scene::SkyboxShader::SixSided || shader == scene::SkyboxShader::Cubemap;
}

std::optional<ReferenceImage> renderReference(const scene::Scene& scene, const std::vector<StandardMaterial>& materials,
                                              const ReferenceOptions& options, DiagnosticList& diagnostics) {
  std::vector<ReferenceMaterial> tutorial(materials.size());
  for (size_t i = 0; i < materials.size(); ++i) tutorial[i].tutorial = materials[i];
  return renderReference(scene, tutorial, options, diagnostics);
}

struct LoadedReferenceScene::Parts {
  const scene::Scene& scene;
  const std::vector<ReferenceMaterial>& materials;
  std::vector<LightSource> lights;
  std::vector<int> slot;  // per scene light, its index in `lights`; -1 when disabled
  std::vector<scene::Mesh> meshes;
  std::vector<size_t> order;  // the objects in the order they are drawn
  std::optional<ReferenceProbe> probe;
  std::optional<ReferenceSkybox> skybox;
};

LoadedReferenceScene::LoadedReferenceScene(std::unique_ptr<const Parts> parts) : parts_(std::move(parts)) {}
LoadedReferenceScene::LoadedReferenceScene(LoadedReferenceScene&&) noexcept = default;
LoadedReferenceScene& LoadedReferenceScene::operator=(LoadedReferenceScene&&) noexcept = default;
LoadedReferenceScene::~LoadedReferenceScene() = default;

std::optional<LoadedReferenceScene> LoadedReferenceScene::load(const scene::Scene& scene,
                                                               const std::vector<ReferenceMaterial>& materials,
                                                               DiagnosticList& diagnostics) {
  if (materials.size() != scene.objects.size()) {
    diagnostics.error({scene.file, 0, 0}, "the reference needs one material per object");
    return std::nullopt;
  }
  if (scene.width <= 0 || scene.height <= 0) {
    diagnostics.error({scene.file, 0, 0}, "the image is empty");
    return std::nullopt;
  }
  auto parts = std::make_unique<Parts>(Parts{scene, materials});
  parts->slot.assign(scene.lights.size(), -1);
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    if (!scene.lights[i].enabled) continue;
    auto source = LightSource::create(scene.lights[i], diagnostics);
    if (!source) return std::nullopt;
    parts->slot[i] = static_cast<int>(parts->lights.size());
    parts->lights.push_back(std::move(*source));
  }
  for (const scene::Object& object : scene.objects) {
    auto mesh = scene::objectMesh(object, diagnostics);
    if (!mesh) return std::nullopt;
    parts->meshes.push_back(std::move(*mesh));
  }
  // By queue; the opaque queues (up to 2500) front to back, the later ones
  // back to front, as Unity's forward renderer sorts them.
  std::vector<double> distance(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::Bounds b = transformBounds(meshBounds(parts->meshes[i]), scene.objects[i].localToWorld());
    distance[i] = scene::sortDistance(scene, b.center);
  }
  std::vector<size_t>& order = parts->order;
  order.resize(scene.objects.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const int qa = materials[a].queue, qb = materials[b].queue;
    if (qa != qb) return qa < qb;
    return qa <= 2500 ? distance[a] < distance[b] : distance[a] > distance[b];
  });

  // One probe for the scene, however many Standard materials read it.
  if (std::any_of(materials.begin(), materials.end(), [](const ReferenceMaterial& m) {
        return m.model == ShadingModel::UnityStandard || m.model == ShadingModel::UnityStandardSpecular;
      }))
    parts->probe.emplace(scene);
  if (scene.skybox) {
    const auto name = scene::declaredShaderName(scene.skybox->shader, diagnostics);
    if (!name) return std::nullopt;
    const scene::SkyboxShader shader = scene::skyboxShaderFromName(*name);
    if (referenceDrawsSkybox(shader)) {
      auto textures = scene::loadSkyboxTextures(scene, *scene.skybox, shader, diagnostics);
      if (!textures) return std::nullopt;
      parts->skybox = ReferenceSkybox{shader, std::move(*textures)};
    }
  }
  return LoadedReferenceScene(std::move(parts));
}

ReferenceImage LoadedReferenceScene::render(const ReferenceOptions& options) const {
  const Parts& p = *parts_;
  ReferenceFrame frame(p.scene, options, p.lights, p.slot, p.probe ? &*p.probe : nullptr,
                       p.skybox ? &*p.skybox : nullptr);
  for (size_t i : p.order) frame.drawObject(i, p.meshes[i], p.materials[i]);
  return frame.take();
}

std::optional<ReferenceImage> renderReference(const scene::Scene& scene, const std::vector<ReferenceMaterial>& materials,
                                              const ReferenceOptions& options, DiagnosticList& diagnostics) {
  const std::optional<LoadedReferenceScene> loaded = LoadedReferenceScene::load(scene, materials, diagnostics);
  if (!loaded) return std::nullopt;
  return loaded->render(options);
}

}  // namespace prism::reference
