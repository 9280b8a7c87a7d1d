#include "prism/validation/validation.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "prism/compiler/pipeline/unity_defines.h"
#include "prism/manifest/content_hash.h"
#include "prism/reference/legacy_lighting.h"
#include "prism/reference/reference_renderer.h"
#include "prism/reference/texel_precision.h"
#include "prism/reference/unlit_model.h"
#include "prism/reference/vertex_lit.h"
#include "prism/runtime/material_resolution.h"
#include "prism/runtime/pass_selection.h"
#include "prism/scene/image_compare.h"
#include "prism/runtime/renderer.h"
#include "prism/runtime/shader_library.h"
#include "prism/tools/compiling_shader_provider.h"
#include "prism/validation/exercise_scenes.h"
#include "prism/validation/heat_map.h"
#include "prism/scene/png.h"

namespace prism::validation {
namespace {

namespace fs = std::filesystem;
using scene::Vec4;


std::string fileSafe(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '+' ? c : '_';
  return out;
}

// A case of an exercising scene: "<shader>-pass<N>-<KW1+KW2|nokeywords>-<space>-<scene>",
// so every variant of a many-keyword shader gets its own images.
std::string exerciseCaseName(const VariantId& id, scene::ColorSpace space, const std::string& sceneName) {
  std::string keywords;
  for (const std::string& k : id.keywords) keywords += (keywords.empty() ? "" : "+") + k;
  return id.shader + "-pass" + std::to_string(id.pass) + "-" + (keywords.empty() ? "nokeywords" : keywords) + "-" +
         scene::colorSpaceName(space) + "-" + sceneName;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out.empty() ? "(no keywords)" : out;
}

std::vector<reference::PropertyDeclaration> declarations(const std::vector<manifest::ShaderProperty>& properties) {
  std::vector<reference::PropertyDeclaration> out;
  for (const manifest::ShaderProperty& p : properties) {
    reference::PropertyDeclaration d;
    d.name = p.name;
    d.type = manifest::propertyTypeName(p.type);
    d.texture = p.defaultTexture;
    d.numbers = p.defaultNumbers;
    const bool vector = p.type == manifest::PropertyType::Color || p.type == manifest::PropertyType::Vector;
    while (vector && d.numbers.size() < 4) d.numbers.push_back(d.numbers.size() == 3 ? 1 : 0);
    d.gamma = p.hasAttribute("Gamma");
    d.hdr = p.hasAttribute("HDR");
    out.push_back(std::move(d));
  }
  return out;
}

// A shader loaded from a manifest folder, with what judging it needs.
struct ShaderUnderTest {
  std::unique_ptr<runtime::LoadedShader> loaded;
  std::string manifestDirectory;
  LightingModel model = LightingModel::None;  // never Auto
  std::vector<reference::PropertyDeclaration> properties;
  // Lambert and BlinnPhong: where the generated ForwardBase evaluates the SH.
  reference::ShEvaluation sh = reference::ShEvaluation::PerVertex;

  bool judged() const { return model != LightingModel::None; }
};

reference::ShadingModel shadingModel(LightingModel model) {
  switch (model) {
    case LightingModel::UnityStandard: return reference::ShadingModel::UnityStandard;
    case LightingModel::UnityStandardSpecular: return reference::ShadingModel::UnityStandardSpecular;
    case LightingModel::Unlit: return reference::ShadingModel::Unlit;
    case LightingModel::VertexLit: return reference::ShadingModel::VertexLit;
    case LightingModel::Lambert: return reference::ShadingModel::Lambert;
    case LightingModel::BlinnPhong: return reference::ShadingModel::BlinnPhong;
    default: return reference::ShadingModel::Tutorial;
  }
}

reference::BlendFactor blendFactor(manifest::BlendFactor f) {
  using F = manifest::BlendFactor;
  using R = reference::BlendFactor;
  switch (f) {
    case F::Zero: return R::Zero;
    case F::SrcAlpha: return R::SrcAlpha;
    case F::OneMinusSrcAlpha: return R::OneMinusSrcAlpha;
    case F::SrcColor: return R::SrcColor;
    case F::OneMinusSrcColor: return R::OneMinusSrcColor;
    case F::DstColor: return R::DstColor;
    case F::OneMinusDstColor: return R::OneMinusDstColor;
    default: return R::One;
  }
}

// The pass the forward renderer draws the object's lighting with: ForwardBase,
// else Vertex, else the first pass with a program.
const manifest::Pass* lightingPass(const runtime::LoadedShader& shader) {
  for (const char* mode : {"ForwardBase", "Vertex"})
    if (const manifest::Pass* p = shader.passWithLightMode(mode)) return p;
  for (const manifest::Pass& p : shader.passes)
    if (p.hasProgram()) return &p;
  return nullptr;
}

// Whether the pass declares Unity's fog keywords (multi_compile_fog): it applies the scene's fog.
bool declaresFog(const manifest::Pass& pass) {
  for (const variants::KeywordDeclaration& d : pass.keywordSpace.declarations)
    if (std::find(d.options.begin(), d.options.end(), "FOG_LINEAR") != d.options.end()) return true;
  return false;
}

// `#pragma target`, Unity's default 2.5 when none is written: below 3.0 UnityCG.cginc fogs per vertex.
double shaderTarget(const manifest::Pass& pass) { return pass.target.empty() ? 2.5 : std::atof(pass.target.c_str()); }

// The lighting model a generated pass was generated with, as its
// `#pragma surface` names it (the manifest's `generated.lightingModel`); ""
// for a pass written by hand.
std::string generatedLightingModel(const manifest::Pass& pass) {
  return pass.generated ? pass.generated->lightingModel : "";
}

class Validator {
 public:
  Validator(const ValidationOptions& options, DiagnosticList& diagnostics)
      : options_(options), diagnostics_(diagnostics), provider_(options.compile) {
    report_.thresholdSteps = options.thresholdSteps;
    textures_ = (fs::path(options.workDirectory) / "textures").string();
    if (options.unityShaders) provider_.setUnityShaders(*options.unityShaders);
  }

  bool prepare() { return writeExerciseTextures(textures_, diagnostics_); }
  // A .shader compiled for `space` into the work folder (once).
  const ShaderUnderTest* compiled(const std::string& shaderPath, scene::ColorSpace space);
  const ShaderUnderTest* fromManifest(const std::string& manifestPath);
  void exerciseEveryVariant(const ShaderUnderTest& shader);
  void expectWork(size_t items) { total_ += items; }
  void oneDone() {
    if (options_.progress) options_.progress(++done_, total_);
  }
  bool validateSceneFile(const std::string& path, std::string manifestDirectory);
  ValidationReport take() { return std::move(report_); }

 private:
  ValidationCase runCase(const scene::Scene& scene, const std::string& manifestDirectory,
                         const std::optional<VariantId>& target, std::string name, bool strict);
  bool judgeable(const scene::Scene& scene, const std::string& manifestDirectory);
  std::optional<reference::ReferenceMaterial> referenceMaterial(const scene::Scene& scene, const scene::Material& material,
                                                                const ShaderUnderTest* shader);
  std::string uniqueName(std::string name);
  // A `unity:NAME` shader of the scene as the file that has that ShaderLab name.
  bool findUnityShader(scene::Material& material, const std::string& scenePath, const std::string& where);

  const ValidationOptions& options_;
  DiagnosticList& diagnostics_;
  // Shaders the scene reaches by name (Fallback, UsePass, `unity:NAME`), compiled on the fly.
  tools::CompilingShaderProvider provider_;
  std::string textures_;
  ValidationReport report_;
  std::map<std::string, std::unique_ptr<ShaderUnderTest>> shaders_;  // by manifest path
  std::set<std::string> caseNames_;
  size_t done_ = 0, total_ = 0;  // progress
};

// Case names are file names: long ones are cut (file systems allow 255
// bytes; ".reference.png" follows) and any that still meet get "-2", "-3".
std::string Validator::uniqueName(std::string name) {
  const size_t kMaxLength = 200;
  if (name.size() > kMaxLength) name = name.substr(0, kMaxLength - 17) + "-" + sha256Hex(name).substr(0, 16);
  std::string unique = name;
  for (int n = 2; !caseNames_.insert(unique).second; ++n) unique = name + "-" + std::to_string(n);
  return unique;
}

bool Validator::judgeable(const scene::Scene& scene, const std::string& manifestDirectory) {
  if (scene.skybox) {
    DiagnosticList ignored;
    const auto name = scene::declaredShaderName(scene.skybox->shader, ignored);
    if (!name || !reference::referenceDrawsSkybox(scene::skyboxShaderFromName(*name))) return false;
  }
  for (const scene::Object& o : scene.objects) {
    const std::string manifest = (fs::path(manifestDirectory) / manifestFileName(o.material.shader)).string();
    const ShaderUnderTest* s = shaders_.count(manifest) ? shaders_[manifest].get() : fromManifest(manifest);
    if (!s || !s->judged()) return false;
  }
  return true;
}

// The object's material as its model reads it, with the lighting pass's
// blending, depth writes, culling and queue.
std::optional<reference::ReferenceMaterial> Validator::referenceMaterial(const scene::Scene& scene,
                                                                         const scene::Material& material,
                                                                         const ShaderUnderTest* shader) {
  reference::ReferenceMaterial m;
  const std::vector<reference::PropertyDeclaration> none;
  const std::vector<reference::PropertyDeclaration>& declared = shader ? shader->properties : none;
  DiagnosticList ignored;
  m.model = shadingModel(shader ? shader->model : LightingModel::None);
  if (m.model == reference::ShadingModel::Tutorial) {
    auto tutorial = reference::resolveStandardMaterial(scene, material, declared, ignored);
    if (!tutorial) return std::nullopt;
    m.tutorial = std::move(*tutorial);
    return m;
  }
  auto unity = reference::resolveUnityMaterial(scene, material, declared, ignored);
  if (!unity) return std::nullopt;
  m.unity = std::move(*unity);
  if (auto recipe = reference::builtinUnlitRecipe(shader->loaded->name)) m.unlit = *recipe;
  if (shader->loaded->name == "Mobile/VertexLit") reference::useMobileVertexLitMaterial(m.unity);
  m.sh = shader->sh;
  if (const manifest::Pass* pass = lightingPass(*shader->loaded)) {
    const runtime::PipelineState state =
        runtime::resolveState(pass->renderState, runtime::resolveMaterial(scene, material, *shader->loaded));
    // A surface shader other than the built-ins: Legacy Diffuse's surf (Legacy Specular's for
    // BlinnPhong), alpha-blended where the pass blends.
    m.legacy.alphaBlended = state.blend.enabled;
    m.legacy.specular = m.model == reference::ShadingModel::BlinnPhong;
    if (auto recipe = reference::builtinLegacyRecipe(shader->loaded->name)) m.legacy = *recipe;
    m.blend = {state.blend.enabled, blendFactor(state.blend.src), blendFactor(state.blend.dst)};
    m.zWrite = state.zWrite;
    m.cull = state.cull == manifest::CullMode::Off     ? reference::CullMode::Off
             : state.cull == manifest::CullMode::Front ? reference::CullMode::Front
                                                       : reference::CullMode::Back;
    // Queue is a SubShader tag; one the runtime refuses never gets this far.
    const std::vector<manifest::SubShader>& subShaders = shader->loaded->subShaders;
    if (pass->subShader < subShaders.size())
      if (const std::string* queue = manifest::findTag(subShaders[pass->subShader].tags, "Queue"))
        m.queue = runtime::parseRenderQueue(*queue).value_or(m.queue);
    m.fog = declaresFog(*pass);
    m.fogPerVertex = shaderTarget(*pass) < 3.0;
  }
  return m;
}

const ShaderUnderTest* Validator::fromManifest(const std::string& manifestPath) {
  if (auto it = shaders_.find(manifestPath); it != shaders_.end()) return it->second.get();
  auto loaded = runtime::loadManifest(manifestPath, diagnostics_);
  if (!loaded) return nullptr;
  auto s = std::make_unique<ShaderUnderTest>();
  s->manifestDirectory = fs::path(manifestPath).parent_path().string();
  s->properties = declarations(loaded->properties);
  s->loaded = std::make_unique<runtime::LoadedShader>(std::move(*loaded));
  const manifest::Pass* pass = lightingPass(*s->loaded);
  const IncludeResolver includes = provider_.optionsFor(s->loaded->source).includes;
  s->model = options_.model != LightingModel::Auto
                 ? options_.model
                 : chooseLightingModel(s->loaded->source, s->loaded->name, includes,
                                       pass ? generatedLightingModel(*pass) : "");
  // Unity's includes split ShadeSH9 by shader target; the shader library's evaluates it per pixel.
  if (includesFromShaderLibrary("Lighting.cginc", s->loaded->source, includes))
    s->sh = reference::ShEvaluation::PerPixel;
  else if (pass && std::stoi(pipeline::shaderTargetNumber(pass->target)) >= 30)
    s->sh = reference::ShEvaluation::Split;
  return (shaders_[manifestPath] = std::move(s)).get();
}

const ShaderUnderTest* Validator::compiled(const std::string& shaderPath, scene::ColorSpace space) {
  const std::string folder = (fs::path(options_.workDirectory) / "manifests" / scene::colorSpaceName(space)).string();
  const std::string manifest = (fs::path(folder) / manifestFileName(shaderPath)).string();
  if (auto it = shaders_.find(manifest); it != shaders_.end()) return it->second.get();
  CompileOptions compile = provider_.optionsFor(shaderPath);
  compile.colorSpace = space;
  compile.noteDescriptorLayouts = false;
  auto result = compileShader(shaderPath, compile, diagnostics_);
  if (!result || diagnostics_.hasErrors() || !writeCompiledShader(*result, folder, diagnostics_)) return nullptr;
  return fromManifest(manifest);
}

ValidationCase Validator::runCase(const scene::Scene& scene, const std::string& manifestDirectory,
                                  const std::optional<VariantId>& target, std::string name, bool strict) {
  ValidationCase c;
  c.name = uniqueName(fileSafe(name));
  c.colorSpace = scene.colorSpace;
  if (target) c.variants.push_back(*target);

  runtime::RendererOptions renderer;
  renderer.shaders.manifestDirectory = manifestDirectory;
  renderer.shaders.provider = &provider_;
  renderer.device = options_.device;
  runtime::RenderOptions render;
  render.floatTarget = true;
  render.plan.allowFallback = !strict;
  DiagnosticList renderDiagnostics;
  const auto gpu = runtime::renderScene(scene, renderer, render, renderDiagnostics);
  for (const Diagnostic& d : renderDiagnostics)
    if (d.severity == Severity::Error) c.failures.push_back("render: " + d.message);
  if (!gpu) return c;
  for (const std::string& m : gpu->validationMessages) c.failures.push_back("Vulkan validation: " + m);
  for (const runtime::PlanWarning& w : gpu->stats.uniformWarnings) c.warnings.push_back(w.message);
  for (const std::string& m : gpu->validationWarnings) c.warnings.push_back("Vulkan validation: " + m);

  // The frame must have drawn the variant it was built for, exactly.
  if (target) {
    const bool drawn = std::any_of(gpu->draws.begin(), gpu->draws.end(), [&](const runtime::DrawInfo& d) {
      return d.pass == target->pass && d.keywords == target->keywords && d.exactVariant;
    });
    if (!drawn) c.failures.push_back("the scene did not draw pass " + std::to_string(target->pass) + " with " +
                                     joined(target->keywords) + " exactly");
  } else {
    for (const runtime::VariantUse& u : gpu->stats.variantsUsed) c.variants.push_back({u.shader, u.pass, u.lightMode, u.keywords});
  }
  for (const std::string& f : gpu->stats.fallbacks) c.failures.push_back("variant fallback: " + f);

  c.standardModel = judgeable(scene, manifestDirectory);
  std::vector<reference::ReferenceMaterial> materials;
  for (const scene::Object& o : scene.objects) {
    const std::string manifest = (fs::path(manifestDirectory) / manifestFileName(o.material.shader)).string();
    const ShaderUnderTest* s = fromManifest(manifest);
    auto m = referenceMaterial(scene, o.material, s);
    if (!m) {
      c.failures.push_back("reference: cannot resolve the material of '" + o.name + "'");
      return c;
    }
    materials.push_back(std::move(*m));
  }
  DiagnosticList referenceDiagnostics;
  const auto loaded = reference::LoadedReferenceScene::load(scene, materials, referenceDiagnostics);
  for (const Diagnostic& d : referenceDiagnostics)
    if (d.severity == Severity::Error) c.failures.push_back("reference: " + d.message);
  if (!loaded) return c;
  const reference::ReferenceImage ref = loaded->render({});

  reference::ReferenceComparison diff = reference::compareWithReference(gpu->image, ref, {options_.thresholdSteps, true});
  bool allowed = false;
  if (c.standardModel && diff.metrics.overThreshold > 0) {
    // Over the threshold somewhere: allow each pixel what the device's
    // sub-texel precision may move it by (texel_precision.h), and compare again.
    const std::vector<float> allowance =
        reference::texelPrecisionAllowance(*loaded, {}, ref, static_cast<int>(gpu->subTexelPrecisionBits));
    diff = reference::compareWithReference(gpu->image, ref, {options_.thresholdSteps, true, &allowance});
    allowed = true;
  }
  c.metrics = diff.metrics;
  c.coveredPixels = ref.coverage.coveredPixels();
  c.gpu = reference::displayImage(gpu->image, scene.colorSpace);
  c.reference = reference::displayImage(ref);
  c.heatMap = heatMap(diff, options_.thresholdSteps);

  const reference::ComparisonMetrics& m = c.metrics;
  char line[200];
  if (m.nonFinite) c.failures.push_back(std::to_string(m.nonFinite) + " pixels are NaN or infinite");
  if (c.coveredPixels == 0) c.failures.push_back("no object covers a pixel");
  if (c.standardModel && m.overThreshold > 0) {
    std::snprintf(line, sizeof line, "max error %.3f/255 at (%d, %d) is over %.3f/255 (%zu pixels, %.3f%%%s)",
                  m.worstOverSteps, m.worstOverX, m.worstOverY, options_.thresholdSteps, m.overThreshold,
                  100 * m.shareOverThreshold(), allowed ? ", beyond their texel-edge allowance" : "");
    c.failures.push_back(line);
  }
  if (!c.standardModel && c.coveredPixels && !scene.ambient.sky) {
    // Something must have been drawn where the objects are.
    const size_t pixels = static_cast<size_t>(scene.width) * scene.height;
    const Vec4 clear = scene.camera.background;
    size_t drawn = 0;
    for (size_t i = 0; i < pixels; ++i) {
      if (ref.coverage.object[i] < 0) continue;
      const float* g = &gpu->image.pixels[i * 4];
      const double bg[3] = {clear.x, clear.y, clear.z};
      for (int k = 0; k < 3; ++k)
        if (std::abs(reference::outputValue(g[k], scene.colorSpace) - bg[k]) > 0.5 / 255) {
          ++drawn;
          break;
        }
    }
    if (drawn == 0) c.failures.push_back("nothing is drawn where the objects are");
  }
  // A golden image beside a scene file.
  const std::string golden = scene.file + ".expected.png";
  if (!target && fs::exists(golden)) {
    DiagnosticList goldenDiagnostics;
    if (auto expected = scene::loadPng(golden, goldenDiagnostics)) {
      const scene::ImageComparison g = compareImages(c.gpu, *expected, 3.0 / 255, 1);
      if (!g.sameSize || g.mismatched > g.pixels / 1000) {
        std::snprintf(line, sizeof line, "differs from %s: %zu of %zu pixels off by more than 3/255", golden.c_str(),
                      g.mismatched, g.pixels);
        c.failures.push_back(line);
      }
    }
  }
  return c;
}

void Validator::exerciseEveryVariant(const ShaderUnderTest& shader) {
  const runtime::LoadedShader& s = *shader.loaded;
  const scene::ColorSpace space = s.colorSpace;
  for (const manifest::Pass& pass : s.passes)
    for (const manifest::Variant& variant : pass.variants) {
      const std::string lightMode = pass.lightMode.value_or("");
      const VariantId id{s.name, pass.index, lightMode, variant.keywords};
      auto exercise = exerciseScene(s.source, lightMode, variant.keywords, space, options_.width,
                                    options_.height, textures_);
      if (exercise && shader.model != LightingModel::Standard && shader.model != LightingModel::None)
        useUnityPropertyNames(exercise->scene, shader.model == LightingModel::UnityStandardSpecular);
      if (!exercise) {
        report_.skipped.push_back({id, "LightMode '" + lightMode + "' is not drawn by the forward renderer"});
        oneDone();
        continue;
      }
      ValidationCase c = runCase(exercise->scene, shader.manifestDirectory, id,
                                 exerciseCaseName(id, space, exercise->name), true);
      c.scene = exercise->name;
      c.description = exercise->description;
      report_.cases.push_back(std::move(c));
      oneDone();
    }
}

bool Validator::findUnityShader(scene::Material& material, const std::string& scenePath, const std::string& where) {
  const std::string prefix(runtime::kShaderNamePrefix);
  if (material.shader.rfind(prefix, 0) != 0) return true;
  if (!options_.unityShaders) {
    diagnostics_.error({scenePath, 0, 0},
                       where + ": '" + material.shader + "' needs Unity's built-in shaders: give --unity-shaders DIR");
    return false;
  }
  const auto file = provider_.findShaderByName(material.shader.substr(prefix.size()), scenePath);
  if (!file) {
    diagnostics_.error({scenePath, 0, 0}, where + ": no shader named '" + material.shader.substr(prefix.size()) +
                                              "' in " + *options_.unityShaders);
    return false;
  }
  material.shader = *file;
  return true;
}

bool Validator::validateSceneFile(const std::string& path, std::string manifestDirectory) {
  auto scene = scene::loadScene(path, diagnostics_, {options_.unityShaders.value_or("")});
  if (!scene) return false;
  for (size_t i = 0; i < scene->objects.size(); ++i)
    if (!findUnityShader(scene->objects[i].material, path, "/objects/" + std::to_string(i) + "/material/shader"))
      return false;
  if (scene->skybox && !findUnityShader(*scene->skybox, path, "/skybox/shader")) return false;
  if (manifestDirectory.empty()) {
    // Every shader the scene uses, compiled for its colour space.
    std::vector<std::string> shaders;
    for (const scene::Object& o : scene->objects) shaders.push_back(o.material.shader);
    if (scene->skybox) shaders.push_back(scene->skybox->shader);
    for (const std::string& shader : shaders) {
      const ShaderUnderTest* s = compiled(shader, scene->colorSpace);
      if (!s) return false;
      manifestDirectory = s->manifestDirectory;
    }
  }
  ValidationCase c = runCase(*scene, manifestDirectory, std::nullopt,
                             fs::path(path).stem().stem().string() + "-" +
                                 scene::colorSpaceName(scene->colorSpace),
                             false);
  c.scene = path;
  c.description = "scene file";
  report_.cases.push_back(std::move(c));
  oneDone();
  return true;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool ValidationReport::passed() const {
  return std::all_of(cases.begin(), cases.end(), [](const ValidationCase& c) { return c.passed(); });
}

std::optional<ValidationReport> validate(const std::string& input, const ValidationOptions& options,
                                         DiagnosticList& diagnostics) {
  Validator validator(options, diagnostics);
  if (!validator.prepare()) return std::nullopt;
  std::vector<const ShaderUnderTest*> shaders;
  std::string sceneManifests;  // with scene files: a given manifest folder serves them
  if (!options.scenes.empty()) {
    std::error_code error;
    if (!input.empty() && fs::is_directory(input, error)) sceneManifests = input;
    if (!input.empty() && endsWith(input, ".manifest.json")) sceneManifests = fs::path(input).parent_path().string();
    validator.expectWork(options.scenes.size());
    for (const std::string& path : options.scenes)
      if (!validator.validateSceneFile(path, sceneManifests)) return std::nullopt;
  } else if (!input.empty()) {
    std::error_code error;
    if (fs::is_directory(input, error)) {
      std::vector<std::string> manifests;
      for (const auto& entry : fs::directory_iterator(input, error))
        if (endsWith(entry.path().string(), ".manifest.json")) manifests.push_back(entry.path().string());
      std::sort(manifests.begin(), manifests.end());
      if (manifests.empty()) diagnostics.error({input, 0, 0}, "no *.manifest.json in this folder");
      for (const std::string& m : manifests)
        if (const ShaderUnderTest* s = validator.fromManifest(m)) shaders.push_back(s);
    } else if (endsWith(input, ".manifest.json")) {
      if (const ShaderUnderTest* s = validator.fromManifest(input)) shaders.push_back(s);
    } else if (endsWith(input, ".shader")) {
      if (!fs::exists(input, error))  // the system's reason: a folder on the way may be unreadable
        diagnostics.error({input, 0, 0}, "cannot open file: " + (error ? error.message() : std::string("No such file or directory")));
      for (scene::ColorSpace space : options.colorSpaces)
        if (!diagnostics.hasErrors())
          if (const ShaderUnderTest* s = validator.compiled(input, space)) shaders.push_back(s);
    } else {
      diagnostics.error({input, 0, 0}, "expected a .shader file, a .manifest.json or a folder of manifests");
    }
    if (diagnostics.hasErrors()) return std::nullopt;
  }
  for (const ShaderUnderTest* s : shaders)
    for (const manifest::Pass& pass : s->loaded->passes) validator.expectWork(pass.variants.size());
  for (const ShaderUnderTest* s : shaders) validator.exerciseEveryVariant(*s);
  if (diagnostics.hasErrors()) return std::nullopt;
  ValidationReport report = validator.take();
  // Case names are file names in the report folder: one per case whatever the
  // inputs are (two scene files of one name in different folders, say).
  std::map<std::string, int> seen;
  for (ValidationCase& c : report.cases)
    if (const int earlier = seen[c.name]++; earlier > 0) c.name += "-" + std::to_string(earlier + 1);
  // No case is no evidence: "validation passed" would say more than was checked.
  if (report.cases.empty()) {
    diagnostics.error({input, 0, 0}, report.skipped.empty()
                                         ? "nothing to validate: no pass has a program with variants"
                                         : "nothing to validate: the forward renderer draws none of its " +
                                               std::to_string(report.skipped.size()) + " variants");
    return std::nullopt;
  }
  return report;
}

}  // namespace prism::validation
