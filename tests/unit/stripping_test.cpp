// Variant collections and stripping: the collection format and its
// diagnostics, Unity's shader_feature rule, and the property that matters
// most: stripping to what scenes collect never removes a variant that a
// scene selects (random scenes, collected, stripped, then planned and
// rendered with a missing variant as an error).

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <sstream>

#include "prism/compiler/variant_stripping.h"
#include "prism/runtime/frame_plan.h"
#include "prism/runtime/renderer.h"
#include "prism/tools/compiling_shader_provider.h"
#include "prism/tools/variant_collector.h"
#include "run_command.h"

namespace prism::test {
namespace {

namespace fs = std::filesystem;

const std::string kTutorial = "examples/tutorial/My First Lighting Shader.shader";
const std::string kFeatureLit = "tests/fixtures/collections/feature-lit.shader";

std::string source(const std::string& relative) { return std::string(sourceDir()) + "/" + relative; }

std::string messages(const DiagnosticList& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += formatDiagnostic(d) + "\n";
  return out;
}

CompileOptions testOptions() {
  CompileOptions options;
  options.includes.shaderlibDir = std::string(PRISM_SOURCE_DIR "/shaderlib");
  options.cacheDirectory = (fs::temp_directory_path() / "prism-stripping-test-cache").string();
  options.noteDescriptorLayouts = false;
  return options;
}

TEST(CollectionFormat, ProblemsNameTheJsonPath) {
  DiagnosticList d;
  EXPECT_FALSE(parseCollection("{\n  \"format\": \"prism-variant-collection\",\n  \"formatVersion\": 1,\n"
                               "  \"shaders\": [{\"shader\": \"A\", \"variants\": [{\"pass\": -1, \"keywords\": []},"
                               " {\"pass\": 1}], \"colour\": 1}]\n}",
                               "c.json", d));
  EXPECT_EQ(messages(d),
            "c.json: warning: /shaders/0/colour: unknown key, ignored\n"
            "c.json: error: /shaders/0/variants/0/pass: expected a pass index\n"
            "c.json: error: /shaders/0/variants/1/keywords: missing (use [] for no keywords)\n");
}

TEST(CollectionFormat, SyntaxErrorsHaveALineAndColumn) {
  DiagnosticList d;
  EXPECT_FALSE(parseCollection("{\n  \"format\": ,\n}", "c.json", d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(formatDiagnostic(d.items()[0]).substr(0, 46), "c.json:2:13: error: invalid JSON: syntax error");
}

TEST(CollectionFormat, OtherFilesAreRefused) {
  DiagnosticList d;
  EXPECT_FALSE(parseCollection("{\"format\": \"prism-manifest\", \"shaders\": []}", "m.json", d));
  EXPECT_EQ(messages(d), "m.json: error: /format: not a version 1 Prism variant collection\n");
}

TEST(CollectionFormat, RoundTripsAndMergesWithoutDuplicates) {
  VariantCollection a;
  a.scenes = {"one.scene.json"};
  a.addVariant("S", "s.shader", {1, "ForwardAdd", {"SPOT"}});
  a.addVariant("S", "s.shader", {0, "ForwardBase", {"B", "A"}});
  a.addMaterialKeywords("S", "s.shader", {"A"});
  VariantCollection b = a;
  b.addVariant("S", "s.shader", {0, "ForwardBase", {"A", "B"}});  // the same set
  b.addVariant("T", "t.shader", {0, "ForwardBase", {}});
  a.merge(b);
  EXPECT_EQ(a.variantCount(), 3u);
  DiagnosticList d;
  auto back = parseCollection(collectionJson(a).dump(), "a.json", d);
  ASSERT_TRUE(back) << messages(d);
  EXPECT_EQ(collectionJson(*back), collectionJson(a));
}

TEST(SetChoice, TheEnabledKeywordElseNoneElseTheFirst) {
  variants::KeywordDeclaration withNone, withoutNone;
  withNone.kind = withoutNone.kind = variants::DeclarationKind::ShaderFeature;
  withNone.options = {"", "_A", "_B"};
  withoutNone.options = {"_RED", "_BLUE"};
  EXPECT_EQ(variants::setChoice(withNone, {"_B", "OTHER"}), "_B");
  EXPECT_EQ(variants::setChoice(withNone, {"OTHER"}), "");
  EXPECT_EQ(variants::setChoice(withoutNone, {}), "_RED");
  EXPECT_EQ(variants::setChoice(withoutNone, {"_BLUE"}), "_BLUE");
}

std::vector<std::string> variantNames(const runtime::LoadedShader& shader) {
  std::vector<std::string> out;
  for (const manifest::Pass& pass : shader.passes)
    for (const manifest::Variant& v : pass.variants)
      out.push_back(std::to_string(pass.index) + ": " + variants::describeKeywordNames(v.keywords));
  return out;
}

TEST(Stripping, AllVariantsKeepsMultiCompileAndOnlyTheMaterialsShaderFeatures) {
  CompileOptions options = testOptions();
  options.keepOnly.emplace();
  CollectedShader& entry = options.keepOnly->entry("Tests/Collections/Feature Lit", kFeatureLit);
  entry.allVariants = true;
  entry.materialKeywords = {{"_GLOSSY"}};
  DiagnosticList d;
  auto shader = tools::CompilingShaderProvider(options).keywordModel(source(kFeatureLit), d);
  ASSERT_TRUE(shader) << messages(d);
  EXPECT_EQ(variantNames(*shader),
            (std::vector<std::string>{"0: _GLOSSY _DETAIL_RED", "0: VERTEXLIGHT_ON _GLOSSY _DETAIL_RED",
                                      "1: DIRECTIONAL _GLOSSY", "1: DIRECTIONAL_COOKIE _GLOSSY", "1: POINT _GLOSSY",
                                      "1: POINT_COOKIE _GLOSSY", "1: SPOT _GLOSSY"}));
  EXPECT_TRUE(d.empty()) << messages(d);
}

TEST(Stripping, AStaleCollectionIsAWarningAndAMissingShaderKeepsNothing) {
  CompileOptions options = testOptions();
  options.keepOnly.emplace();
  options.keepOnly->addVariant("Custom/My First Lighting Shader", kTutorial, {1, "ForwardAdd", {"POINT", "SPOT"}});
  DiagnosticList d;
  auto shader = tools::CompilingShaderProvider(options).keywordModel(source(kTutorial), d);
  ASSERT_TRUE(shader);
  EXPECT_TRUE(variantNames(*shader).empty());
  EXPECT_EQ(messages(d), source(kTutorial) +
                             ": warning: the variant collection names pass 1 variant POINT SPOT, which this shader "
                             "does not make: is the collection out of date?\n");
  d = {};
  options.keepOnly = VariantCollection{};
  ASSERT_TRUE(tools::CompilingShaderProvider(options).keywordModel(source(kTutorial), d));
  EXPECT_EQ(messages(d), source(kTutorial) +
                             ": warning: shader 'Custom/My First Lighting Shader' is not in the variant collection: "
                             "every variant is stripped\n");
}

// A random scene over both shaders: 0-6 lights of every type, with and
// without cookies, a random pixel light count, 1-5 objects with random
// materials (shader_feature keywords included).
std::string randomScene(std::mt19937& rng) {
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  auto number = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::ostringstream s;
  s << "{\"image\": {\"width\": 48, \"height\": 32}, \"camera\": {\"position\": [0, 2, -7], \"rotation\": [12, 0, 0]},"
    << "\"quality\": {\"pixelLightCount\": " << pick(5) << "}, \"objects\": [";
  const char* meshes[] = {"sphere", "cube", "quad"};
  const char* featureKeywords[][2] = {{"", ""}, {"_GLOSSY", ""}, {"_DETAIL_BLUE", ""}, {"_GLOSSY", "_DETAIL_RED"}};
  const int objects = 1 + pick(5);
  for (int i = 0; i < objects; ++i) {
    const bool feature = pick(2) == 0;
    s << (i ? "," : "") << "{\"name\": \"O" << i << "\", \"mesh\": \"" << meshes[pick(3)] << "\", \"position\": ["
      << number(-3, 3) << ", " << number(0, 1.5) << ", " << number(-1, 3) << "], \"material\": {\"shader\": \""
      << (feature ? "../../" + kFeatureLit : "../tutorial/My First Lighting Shader.shader") << "\"";
    if (feature) {
      const auto& k = featureKeywords[pick(4)];
      s << ", \"keywords\": [";
      bool first = true;
      for (const char* keyword : k)
        if (*keyword) s << (first ? "" : ", ") << "\"" << keyword << "\"", first = false;
      s << "]";
    }
    s << "}}";
  }
  s << "], \"lights\": [";
  const int lights = pick(7);
  for (int i = 0; i < lights; ++i) {
    const int type = pick(3);
    const bool cookie = pick(3) == 0;
    s << (i ? "," : "") << "{\"name\": \"L" << i << "\", \"intensity\": " << number(0.2, 2)
      << ", \"rotation\": [" << number(10, 80) << ", " << number(-180, 180) << ", 0]";
    if (type == 0) {
      s << ", \"type\": \"directional\"";
      if (cookie) s << ", \"cookie\": \"textures/clouds-cookie.png\", \"cookieSize\": 2";
    } else {
      s << ", \"type\": \"" << (type == 1 ? "point" : "spot") << "\", \"range\": " << number(2, 12) << ", \"position\": ["
        << number(-3, 3) << ", " << number(0.5, 3) << ", " << number(-2, 2) << "]";
      if (cookie && type == 1) s << ", \"cookie\": {\"cross\": \"textures/point-cookie-cross.png\"}";
      if (cookie && type == 2) s << ", \"cookie\": \"textures/spot-cookie.png\"";
    }
    s << "}";
  }
  s << "]}";
  return s.str();
}

TEST(StrippingProperty, NeverRemovesAVariantARandomSceneSelects) {
  std::mt19937 rng(20261214);
  const CompileOptions options = testOptions();
  const std::string where = source("examples/scenes/random.scene.json");  // textures and shaders resolve from here
  size_t variantsSeen = 0;
  for (int i = 0; i < 40; ++i) {
    const std::string text = randomScene(rng);
    SCOPED_TRACE(text);
    DiagnosticList d;
    auto scene = scene::parseScene(text, where, d);
    ASSERT_TRUE(scene) << messages(d);
    auto collection = tools::collectSceneVariants({*scene}, options, d);
    ASSERT_TRUE(collection) << messages(d);
    EXPECT_FALSE(d.hasErrors()) << messages(d);

    CompileOptions strippedOptions = options;
    strippedOptions.keepOnly = *collection;
    tools::CompilingShaderProvider compiler(strippedOptions);
    runtime::RendererOptions renderer;
    renderer.shaders.provider = &compiler;  // no embedded shaders, no manifest folder
    runtime::RenderOptions render;
    // Every scene is planned strictly against the stripped, compiled shaders;
    // every fifth is also rendered on Vulkan.
    auto meshes = runtime::loadSceneMeshes(*scene, d);
    ASSERT_TRUE(meshes);
    runtime::ShaderCache stripped(renderer.shaders, scene->colorSpace);
    auto plan = runtime::planFrame(*scene, meshes->infos, stripped, render.plan, d);
    ASSERT_TRUE(plan) << messages(d);
    for (const CollectedShader& entry : collection->shaders) {
      const runtime::LoadedShader* shader = stripped.get(entry.source, d);
      ASSERT_TRUE(shader);
      EXPECT_EQ(variantNames(*shader).size(), entry.variants.size()) << "stripping kept more than the scene needs";
      variantsSeen += entry.variants.size();
    }
    if (i % 5 == 0) {
      auto result = runtime::renderScene(*scene, renderer, render, d);
      ASSERT_TRUE(result) << messages(d);
      EXPECT_EQ(result->validationMessages, std::vector<std::string>{});
      EXPECT_TRUE(result->stats.fallbacks.empty());
    }
  }
  EXPECT_GT(variantsSeen, 100u);  // the scenes really exercised many variants
}

}  // namespace
}  // namespace prism::test
