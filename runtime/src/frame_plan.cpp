#include "prism/runtime/frame_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "prism/scene/color_space.h"
#include "prism/scene/image.h"
#include "prism/scene/procedural_sky.h"
#include "prism/scene/spherical_harmonics.h"
#include "prism/scene/unity_textures.h"

namespace prism::runtime {
namespace {

using scene::Mat4;
using scene::Vec3;
using scene::Vec4;

constexpr size_t kBatchVertexLimit = 300;

Vec3 linearColor(Vec3 c) { return {scene::srgbToLinear(c.x), scene::srgbToLinear(c.y), scene::srgbToLinear(c.z)}; }

// A light's colour as the shader's light uniforms take it: in the scene's colour space.
Vec3 lightColor(const scene::Scene& s, const scene::Light& light, double weight) {
  const Vec3 c = s.colorSpace == scene::ColorSpace::Linear ? linearColor(light.color) : light.color;
  return c * (light.intensity * weight);
}

std::vector<double> vec(Vec3 v, double w) { return {v.x, v.y, v.z, w}; }
std::vector<double> vec(Vec4 v) { return {v.x, v.y, v.z, v.w}; }

struct ResolvedMaterial {
  std::map<std::string, std::vector<double>> numbers;
  std::map<std::string, TextureSource> textures;
};

// Property defaults from the shader, overridden by the material, converted
// to linear in linear scenes (colours, and floats marked [Gamma]).
ResolvedMaterial resolveMaterial(const scene::Scene& s, const scene::Material& m, const LoadedShader& shader) {
  using manifest::PropertyType;
  ResolvedMaterial r;
  const bool linear = s.colorSpace == scene::ColorSpace::Linear;
  for (const manifest::ShaderProperty& p : shader.properties) {
    const std::string& name = p.name;
    if (manifest::isTexture(p.type)) {
      auto given = m.textures.find(name);
      TextureSource t;
      if (given != m.textures.end() && given->second.find('.') != std::string::npos) {
        t.kind = TextureSource::Kind::File;
        t.name = given->second;
      } else {
        t.kind = TextureSource::Kind::Default;
        t.name = given != m.textures.end() ? given->second : p.defaultTexture;
        if (t.name.empty()) t.name = "gray";
      }
      r.textures[name] = t;
      if (!p.hasAttribute("NoScaleOffset")) r.numbers[name + "_ST"] = {1, 1, 0, 0};
      continue;
    }
    std::vector<double> value = p.defaultNumbers;
    if (auto given = m.numbers.find(name); given != m.numbers.end()) value = given->second;
    const bool vector = p.type == PropertyType::Color || p.type == PropertyType::Vector;
    while (vector && value.size() < 4) value.push_back(value.size() == 3 ? 1 : 0);
    if (linear && p.type == PropertyType::Color && !p.hasAttribute("HDR"))
      for (size_t i = 0; i < 3 && i < value.size(); ++i) value[i] = scene::srgbToLinear(value[i]);
    if (linear && p.hasAttribute("Gamma") && value.size() == 1) value[0] = scene::srgbToLinear(value[0]);
    r.numbers[name] = value;
  }
  // Numbers the shader does not declare as properties (e.g. _MainTex_ST) still reach it.
  std::set<std::string> declared;
  for (const manifest::ShaderProperty& p : shader.properties) declared.insert(p.name);
  for (const auto& [name, value] : m.numbers)
    if (!declared.count(name)) r.numbers[name] = value;
  for (const auto& [name, path] : m.textures)
    if (!r.textures.count(name))
      r.textures[name] = {path.find('.') != std::string::npos ? TextureSource::Kind::File : TextureSource::Kind::Default,
                          path, 0, true};
  return r;
}

// A literal as is; `[_Prop]` by the property's number in Unity's order of the
// enum, or `fallback` when the material has no such number or no value has it.
template <typename E>
E resolved(const manifest::StateValue<E>& value, const ResolvedMaterial& material, E fallback) {
  if (!value.fromProperty()) return value.value;
  auto it = material.numbers.find(value.property);
  if (it == material.numbers.end() || it->second.empty()) return fallback;
  return manifest::enumFromUnityInteger<E>(static_cast<long>(it->second[0])).value_or(fallback);
}

manifest::ColorMask resolved(const manifest::StateValue<manifest::ColorMask>& value, const ResolvedMaterial& material) {
  if (!value.fromProperty()) return value.value;
  auto it = material.numbers.find(value.property);
  const long bits = it == material.numbers.end() || it->second.empty() ? -1 : static_cast<long>(it->second[0]);
  return bits >= 0 && bits <= manifest::ColorMask::kAll ? manifest::ColorMask{static_cast<uint8_t>(bits)}
                                                         : manifest::ColorMask{};
}

template <typename E>
E resolved(const std::optional<manifest::StateValue<E>>& value, const ResolvedMaterial& material, E fallback) {
  return value ? resolved(*value, material, fallback) : fallback;
}

PipelineState resolveState(const manifest::RenderState& state, const ResolvedMaterial& material) {
  using manifest::BlendFactor;
  PipelineState out;
  if (state.blend && !state.blend->off) {
    const manifest::BlendState& b = *state.blend;
    BlendFactors& f = out.blend;
    f.enabled = true;
    f.src = resolved(b.src, material, BlendFactor::One);
    f.dst = resolved(b.dst, material, BlendFactor::Zero);
    f.srcAlpha = b.srcAlpha ? resolved(*b.srcAlpha, material, BlendFactor::One) : f.src;
    f.dstAlpha = b.dstAlpha ? resolved(*b.dstAlpha, material, BlendFactor::Zero) : f.dst;
    // One Zero is no blending at all.
    if (f.src == BlendFactor::One && f.dst == BlendFactor::Zero && f.srcAlpha == BlendFactor::One &&
        f.dstAlpha == BlendFactor::Zero)
      f.enabled = false;
  }
  if (state.blendOp) {
    out.blend.op = resolved(state.blendOp->color, material, manifest::BlendOp::Add);
    out.blend.opAlpha = resolved(state.blendOp->alpha, material, out.blend.op);
  }
  out.zWrite = resolved(state.zWrite, material, manifest::OnOff::On) == manifest::OnOff::On;
  out.zTest = resolved(state.zTest, material, manifest::CompareFunction::LEqual);
  out.cull = resolved(state.cull, material, manifest::CullMode::Back);
  if (state.colorMask) out.colorMask = resolved(state.colorMask->mask, material);
  return out;
}

Mat4 rigidWorldToLight(const scene::Light& light) {
  return scene::inverse(scene::trs(light.position, light.rotation, {1, 1, 1}));
}

// Uniforms are floats: a value beyond float's range would arrive as Inf (and a
// range of 0 would make 1/range infinite and 0·1/range NaN in the matrix).
double finiteInFloat(double value) {
  const double largest = std::numeric_limits<float>::max();
  return std::isnan(value) ? 0 : std::clamp(value, -largest, largest);
}

Mat4 worldToLight(const scene::Light& light) {
  const Mat4 l = rigidWorldToLight(light);
  const double r = finiteInFloat(1 / std::max(light.range, std::numeric_limits<double>::min()));
  switch (light.type) {
    case scene::LightType::Point: return scene::scaling({r, r, r}) * l;
    case scene::LightType::Spot: {
      Mat4 p;
      p.at(0, 0) = r;
      p.at(1, 1) = r;
      p.at(2, 2) = r;
      p.at(3, 2) = finiteInFloat(2 * std::tan(light.spotAngle * scene::kPi / 360) * r);
      return p * l;
    }
    case scene::LightType::Directional: {
      const double s = 1 / light.cookieSize;
      return scene::translation({0.5, 0.5, 0}) * scene::scaling({s, s, 1}) * l;
    }
  }
  return l;
}

void setLightUniforms(const scene::Scene& s, const scene::WeightedLight* weighted, PlannedDraw& draw) {
  if (!weighted) {
    draw.values["_WorldSpaceLightPos0"] = {0, 0, 1, 0};
    draw.values["_LightColor0"] = {0, 0, 0, 0};
    return;
  }
  const scene::Light& light = s.lights[weighted->light];
  draw.values["_LightColor0"] = vec(lightColor(s, light, weighted->weight), 1);
  if (light.type == scene::LightType::Directional)
    draw.values["_WorldSpaceLightPos0"] = vec(-light.forward(), 0);
  else
    draw.values["_WorldSpaceLightPos0"] = vec(light.position, 1);
  draw.matrices["unity_WorldToLight"] = worldToLight(light);
  const size_t index = weighted->light;
  const bool cookie = light.cookie.has_value();
  switch (light.type) {
    case scene::LightType::Point:
      if (cookie) {
        draw.textures["_LightTexture0"] = {TextureSource::Kind::LightCookieCube, light.cookie->image, index, false};
        draw.textures["_LightTextureB0"] = {TextureSource::Kind::Falloff, "", index, false};
      } else {
        draw.textures["_LightTexture0"] = {TextureSource::Kind::Falloff, "", index, false};
      }
      break;
    case scene::LightType::Spot:
      draw.textures["_LightTexture0"] = cookie ? TextureSource{TextureSource::Kind::LightCookie2D, light.cookie->image, index, false}
                                               : TextureSource{TextureSource::Kind::DefaultSpotCookie, "", index, false};
      draw.textures["_LightTextureB0"] = {TextureSource::Kind::Falloff, "", index, false};
      break;
    case scene::LightType::Directional:
      if (cookie) draw.textures["_LightTexture0"] = {TextureSource::Kind::LightCookie2D, light.cookie->image, index, true};
      break;
  }
}

void setVertexLights(const scene::Scene& s, const std::vector<scene::WeightedLight>& vertex, PlannedDraw& draw) {
  std::vector<double> x(4, 0), y(4, 0), z(4, 0), atten(4, 0), colors(8 * 4, 0);
  for (size_t i = 0; i < vertex.size() && i < 4; ++i) {
    const scene::Light& light = s.lights[vertex[i].light];
    x[i] = light.position.x;
    y[i] = light.position.y;
    z[i] = light.position.z;
    atten[i] = finiteInFloat(25 / (light.range * light.range));
    const Vec3 c = lightColor(s, light, vertex[i].weight);
    colors[i * 4] = c.x, colors[i * 4 + 1] = c.y, colors[i * 4 + 2] = c.z, colors[i * 4 + 3] = 1;
  }
  draw.values["unity_4LightPosX0"] = x;
  draw.values["unity_4LightPosY0"] = y;
  draw.values["unity_4LightPosZ0"] = z;
  draw.values["unity_4LightAtten0"] = atten;
  draw.values["unity_LightColor"] = colors;
}

scene::Sh9 objectSh(const scene::Scene& s, const scene::ObjectLighting& lit, Vec3 center) {
  scene::Sh9 sh{};
  if (s.ambient.sky) {
    Vec3 sunDirection, sunColor;
    skySun(s, sunDirection, sunColor);
    const scene::ProceduralSky& sky = *s.ambient.sky;
    scene::addEnvironment(sh, [&](Vec3 d) { return skyRadiance(sky, d, sunDirection, sunColor) * s.ambient.intensity; },
                             2048);
  } else {
    scene::addAmbient(sh, linearColor(s.ambient.color) * s.ambient.intensity);
  }
  for (const scene::WeightedLight& w : lit.sphericalHarmonics) {
    const scene::Light& light = s.lights[w.light];
    Vec3 toward = -light.forward();
    double attenuation = 1;
    if (light.type != scene::LightType::Directional) {
      const Vec3 d = light.position - center;
      toward = scene::normalize(d);
      attenuation = scene::falloff(scene::dot(d, d) / (light.range * light.range));
    }
    scene::addDirectionalLight(sh, toward, linearColor(light.color) * (light.intensity * attenuation * w.weight));
  }
  return sh;
}

void setSh(const scene::Sh9& sh, PlannedDraw& draw) {
  const scene::PackedSh p = scene::packSh(sh);
  draw.values["unity_SHAr"] = vec(p.shAr);
  draw.values["unity_SHAg"] = vec(p.shAg);
  draw.values["unity_SHAb"] = vec(p.shAb);
  draw.values["unity_SHBr"] = vec(p.shBr);
  draw.values["unity_SHBg"] = vec(p.shBg);
  draw.values["unity_SHBb"] = vec(p.shBb);
  draw.values["unity_SHC"] = vec(p.shC);
}

bool sameMaterial(const scene::Material& a, const scene::Material& b) {
  return a.shader == b.shader && a.numbers == b.numbers && a.textures == b.textures && a.keywords == b.keywords;
}

std::optional<scene::Mesh> objectMesh(const scene::MeshRef& mesh, DiagnosticList& diagnostics) {
  if (mesh.primitive == "sphere") return scene::makeSphere();
  if (mesh.primitive == "cube") return scene::makeCube();
  if (mesh.primitive == "plane") return scene::makePlane();
  if (mesh.primitive == "quad") return scene::makeQuad();
  return scene::loadObj(mesh.objFile, diagnostics);
}

}  // namespace

std::optional<SceneMeshes> loadSceneMeshes(const scene::Scene& s, DiagnosticList& diagnostics) {
  SceneMeshes out;
  for (const scene::Object& object : s.objects) {
    std::optional<scene::Mesh> mesh = objectMesh(object.mesh, diagnostics);
    if (!mesh) return std::nullopt;
    const scene::Bounds b = meshBounds(*mesh);
    out.infos.push_back({mesh->positions.size(), b.center, b.extents});
    out.meshes.push_back(std::move(*mesh));
  }
  return out;
}


std::optional<FramePlan> planFrame(const scene::Scene& s, const std::vector<MeshInfo>& meshes, ShaderCache& shaders,
                                   const PlanOptions& options, DiagnosticList& diagnostics) {
  FramePlan plan;
  const scene::Camera& camera = s.camera;
  plan.view = scene::inverse(scene::trs(camera.position, camera.rotation, {1, 1, 1}));
  plan.projection = scene::perspective(camera.fieldOfView, double(s.width) / s.height, camera.nearPlane, camera.farPlane);
  const Mat4 viewProjection = plan.projection * plan.view;
  const int errorsBefore = diagnostics.errorCount();
  std::set<std::string> reportedMissing;

  // Lighting per object, and the order objects are drawn in.
  std::vector<size_t> materialGroup(s.objects.size());
  std::vector<double> distance(s.objects.size());
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const scene::Bounds b = transformBounds({meshes[i].center, meshes[i].extents}, s.objects[i].localToWorld());
    plan.boundsCenter.push_back(b.center);
    plan.boundsExtents.push_back(b.extents);
    plan.lighting.push_back(scene::assignLights(s, b.center, b.extents));
    distance[i] = scene::length(b.center - camera.position);
    materialGroup[i] = i;
    for (size_t j = 0; j < i; ++j)
      if (sameMaterial(s.objects[i].material, s.objects[j].material)) {
        materialGroup[i] = materialGroup[j];
        break;
      }
  }
  std::vector<size_t> order(s.objects.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const std::string& sa = s.objects[a].material.shader;
    const std::string& sb = s.objects[b].material.shader;
    if (sa != sb) return sa < sb;
    if (materialGroup[a] != materialGroup[b]) return materialGroup[a] < materialGroup[b];
    return distance[a] < distance[b];
  });

  for (size_t objectIndex : order) {
    const scene::Object& object = s.objects[objectIndex];
    const scene::ObjectLighting& lit = plan.lighting[objectIndex];
    plan.lights.pixel += (lit.mainLight ? 1 : 0) + lit.additive.size();
    plan.lights.vertex += lit.vertex.size();
    plan.lights.sphericalHarmonics += lit.sphericalHarmonics.size();
    const LoadedShader* shader = shaders.get(object.material.shader, diagnostics);
    if (!shader) continue;
    const ResolvedMaterial material = resolveMaterial(s, object.material, *shader);

    auto makeDraw = [&](const manifest::Pass& pass, std::vector<std::string> keywords) -> std::optional<PlannedDraw> {
      PlannedDraw draw;
      draw.objects = {objectIndex};
      draw.shader = object.material.shader;
      draw.loaded = shader;
      draw.pass = &pass;
      draw.requestedKeywords = keywords;
      keywords = variants::withShaderFeatureDefaults(pass.keywordSpace, keywords);
      auto selection = variants::selectVariant(pass.keywordSpace, keywords);
      // Built only for a missing variant, not for every draw.
      auto missingMessage = [&] {
        return "shader '" + shader->name + "', pass " + std::to_string(pass.index) + " (" + pass.lightMode.value_or("") +
               "): no variant for " + variants::describeKeywordNames(keywords);
      };
      if (!selection) {
        const std::string missing = missingMessage();
        if (reportedMissing.insert(missing).second)
          diagnostics.error({s.file, 0, 0}, missing + " (the pass has no variants at all)");
        return std::nullopt;
      }
      draw.variant = selection->index;
      draw.exactVariant = selection->exact;
      if (!selection->exact) {
        const std::string missing = missingMessage();
        const std::string closest = variants::describeKeywordNames(pass.variants[selection->index].keywords);
        if (!options.allowFallback) {
          // Once per missing variant, not once per object that needs it.
          if (reportedMissing.insert(missing).second)
            diagnostics.error({s.file, 0, 0}, missing + " (--allow-fallback would draw " + closest + ")");
          return std::nullopt;
        }
        plan.fallbacks.push_back(missing + "; drew " + closest);
      }
      draw.state = resolveState(pass.renderState, material);
      draw.values = material.numbers;
      draw.textures = material.textures;
      const Mat4 world = object.localToWorld();
      draw.matrices["unity_ObjectToWorld"] = world;
      draw.matrices["unity_WorldToObject"] = scene::inverse(world);
      draw.matrices["unity_MatrixVP"] = viewProjection;
      draw.values["_WorldSpaceCameraPos"] = {camera.position.x, camera.position.y, camera.position.z};
      return draw;
    };

    const manifest::Pass* base = shader->passWithLightMode("ForwardBase");
    if (!base) base = shader->passWithLightMode("");
    if (!base) base = shader->passWithLightMode("Always");
    if (!base) {
      diagnostics.error({object.material.shader, 0, 0}, "shader '" + shader->name + "' has no ForwardBase pass to draw '" +
                                                            object.name + "' with");
      continue;
    }
    std::vector<std::string> baseKeywords = object.material.keywords;
    baseKeywords.push_back("DIRECTIONAL");
    if (!lit.vertex.empty()) baseKeywords.push_back("VERTEXLIGHT_ON");
    auto baseDraw = makeDraw(*base, baseKeywords);
    if (!baseDraw) continue;
    baseDraw->light = lit.mainLight;
    setLightUniforms(s, lit.mainLight ? &*lit.mainLight : nullptr, *baseDraw);
    setVertexLights(s, lit.vertex, *baseDraw);
    setSh(objectSh(s, lit, plan.boundsCenter[objectIndex]), *baseDraw);

    // Dynamic batching: join the previous draw when it is a batch of this material.
    const bool batchable = options.dynamicBatching && meshes[objectIndex].vertexCount <= kBatchVertexLimit &&
                           lit.additive.empty() && lit.vertex.empty() && lit.sphericalHarmonics.empty();
    if (batchable && !plan.draws.empty()) {
      PlannedDraw& last = plan.draws.back();
      const size_t first = last.objects.front();
      const bool lastBatchable = meshes[first].vertexCount <= kBatchVertexLimit && plan.lighting[first].additive.empty() &&
                                 plan.lighting[first].vertex.empty() && plan.lighting[first].sphericalHarmonics.empty();
      if (lastBatchable && last.pass == baseDraw->pass && last.variant == baseDraw->variant &&
          materialGroup[first] == materialGroup[objectIndex] && last.light.has_value() == baseDraw->light.has_value()) {
        last.objects.push_back(objectIndex);
        // Batched vertices are in world space: the renderer transforms them.
        last.matrices["unity_ObjectToWorld"] = Mat4::identity();
        last.matrices["unity_WorldToObject"] = Mat4::identity();
        ++plan.savedByBatching;
        continue;
      }
    }
    plan.draws.push_back(std::move(*baseDraw));

    const manifest::Pass* add = shader->passWithLightMode("ForwardAdd");
    if (!add) continue;
    for (const scene::WeightedLight& light : lit.additive) {
      std::vector<std::string> keywords = object.material.keywords;
      keywords.push_back(scene::lightKeyword(s.lights[light.light]));
      auto addDraw = makeDraw(*add, keywords);
      if (!addDraw) continue;
      addDraw->light = light;
      setLightUniforms(s, &light, *addDraw);
      setVertexLights(s, {}, *addDraw);
      setSh(scene::Sh9{}, *addDraw);
      plan.draws.push_back(std::move(*addDraw));
    }
  }
  plan.batches = plan.draws.size();
  if (diagnostics.errorCount() > errorsBefore) return std::nullopt;
  return plan;
}

}  // namespace prism::runtime
