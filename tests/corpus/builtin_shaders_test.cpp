// Unity 5.4.6f3's built-in shaders, unmodified, through `prism compile -I
// CGIncludes` (docs/UNITY.md, "The built-in shaders of Unity 5.4"). The corpus
// is found at ../shared/unity from the source tree or at $PRISM_UNITY_SHADERS;
// without it every test is skipped, saying so.
//
// Which shaders count: of the .shader files under DefaultResources/ and
// DefaultResourcesExtra/, surface shaders (`#pragma surface`) are the surface
// generator's (docs/SURFACE_SHADERS.md): all 59 generate and compile, each
// from a collection sampling its passes' variants; files without a CGPROGRAM or HLSLPROGRAM block (fixed-function
// passes, UsePass) have nothing to compile. The rest are the vertex/fragment
// shaders: Standard and StandardSpecular, whose full variant sets exceed
// 65,536 and which are compiled from a collection, and 65 others, compiled
// with every variant.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.h"
#include "unity_corpus.h"
#include "temp_dir.h"

namespace prism::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kVersion = "builtin_shaders-5.4.6f3";

#define REQUIRE_CORPUS(folder)                         \
  const auto corpusRoot = unityCorpus();                 \
  if (!corpusRoot) GTEST_SKIP() << unityCorpusMissing(); \
  const std::string folder = *corpusRoot + "/" + kVersion;

struct Corpus {
  std::vector<std::string> surface, withoutProgram, vertexFragment;  // paths relative to the corpus folder
};

Corpus classify(const std::string& folder) {
  static const std::regex surface(R"(#pragma\s+surface\b)");
  static const std::regex program(R"((CG|HLSL)PROGRAM)");
  std::vector<std::string> files;
  for (const char* sub : {"DefaultResources", "DefaultResourcesExtra"})
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(fs::path(folder) / sub))
      if (entry.is_regular_file() && entry.path().extension() == ".shader")
        files.push_back(fs::relative(entry.path(), folder).string());
  std::sort(files.begin(), files.end());
  Corpus corpus;
  for (const std::string& file : files) {
    const std::string text = readFileOrEmpty(folder + "/" + file);
    if (std::regex_search(text, surface)) corpus.surface.push_back(file);
    else if (!std::regex_search(text, program)) corpus.withoutProgram.push_back(file);
    else corpus.vertexFragment.push_back(file);
  }
  return corpus;
}

bool isStandard(const std::string& file) {
  const std::string name = fs::path(file).filename().string();
  return name == "Standard.shader" || name == "StandardSpecular.shader";
}

// The first error `prism compile` printed, else the end of what it printed.
std::string firstError(const CommandResult& result) {
  std::istringstream lines(result.err);
  for (std::string line; std::getline(lines, line);)
    if (line.find(": error: ") != std::string::npos) return line;
  return "exit status " + std::to_string(result.exitCode) + ": " + result.err.substr(0, 500);
}

TEST(BuiltinShaders54, ThereAre65VertexFragmentShadersBesidesTheStandardOnes) {
  REQUIRE_CORPUS(folder);
  const Corpus c = classify(folder);
  EXPECT_EQ(c.surface.size(), 59u);
  EXPECT_EQ(c.withoutProgram.size(), 16u);
  ASSERT_EQ(c.vertexFragment.size(), 67u);
  EXPECT_EQ(std::count_if(c.vertexFragment.begin(), c.vertexFragment.end(), isStandard), 2);
}

TEST(BuiltinShaders54, The65CompileUnmodifiedWithEveryVariant) {
  REQUIRE_CORPUS(folder);
  const Corpus c = classify(folder);
  TempDir out;
  size_t compiled = 0, tried = 0;
  std::string failures;
  for (const std::string& file : c.vertexFragment) {
    if (isStandard(file)) continue;
    ++tried;
    const CommandResult result = runPrism({"compile", "-I", folder + "/CGIncludes", "--no-cache", "-j", "2",
                                           folder + "/" + file, "-o", out.str() + "/" + std::to_string(tried)});
    if (result.exitCode == 0)
      ++compiled;
    else
      failures += "  " + file + ": " + firstError(result) + "\n";
  }
  EXPECT_EQ(tried, 65u);
  EXPECT_EQ(compiled, 65u) << compiled << " of " << tried << " compiled; the others, with their first error:\n" << failures;
}

// The 16 without a program are fixed-function (and UsePass): their passes the forward renderer
// draws become programs (compiler/shaderlab/fixed_function.h), and every one still compiles.
TEST(BuiltinShaders54, TheFixedFunctionOnesCompileTranslated) {
  REQUIRE_CORPUS(folder);
  const Corpus c = classify(folder);
  TempDir out;
  size_t compiled = 0, withPrograms = 0;
  std::string failures;
  for (size_t i = 0; i < c.withoutProgram.size(); ++i) {
    const std::string dir = out.str() + "/" + std::to_string(i);
    const CommandResult result =
        runPrism({"compile", "-I", folder + "/CGIncludes", "--no-cache", "-j", "2", folder + "/" + c.withoutProgram[i], "-o", dir});
    if (result.exitCode != 0) {
      failures += "  " + c.withoutProgram[i] + ": " + firstError(result) + "\n";
      continue;
    }
    ++compiled;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".json" && readFileOrEmpty(entry.path().string()).find("\"vertex\": \"vert\"") != std::string::npos)
        ++withPrograms;
  }
  EXPECT_EQ(compiled, c.withoutProgram.size()) << failures;
  // Eight have a pass the forward renderer draws that translates (the particles, Alpha-VertexLit,
  // Mobile-Skybox, ...); the rest have only lightmap passes, texture matrices or UsePass.
  EXPECT_EQ(withPrograms, 8u);
}

TEST(BuiltinShaders54, StandardAndStandardSpecularCompileFromACollection) {
  REQUIRE_CORPUS(folder);
  TempDir out;
  const std::string extra = folder + "/DefaultResourcesExtra/";
  const CommandResult result =
      runPrism({"compile", "-I", folder + "/CGIncludes", "--no-cache", "-j", "2", "--collection",
                "tests/fixtures/collections/unity54-standard.collection.json", extra + "Standard.shader",
                extra + "StandardSpecular.shader", "-o", out.str()});
  ASSERT_EQ(result.exitCode, 0) << firstError(result);
  // Every variant the collection names for each of the nine passes, nothing else.
  EXPECT_NE(result.out.find("Standard.shader: 29 variants (180243 stripped)"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("StandardSpecular.shader: 29 variants (180243 stripped)"), std::string::npos) << result.out;
}

// A collection naming, for every pass of `file`, its first variant (fewest keywords) and its last
// (the last option of every set: lightmaps, shadows, vertex lights, SPOT, FOG_EXP2 on), at a
// small part of the cost of all variants (the 59 have 15,000 or so). The generated code that
// other keywords select is compiled by the golden and bundled-library tests.
// `includes`: the -I arguments (none: the bundled library).
std::string samplingCollection(const std::vector<std::string>& includes, const std::string& path, std::string& problem) {
  std::vector<std::string> args = {"variants", "--json"};
  args.insert(args.end(), includes.begin(), includes.end());
  args.push_back(path);
  const CommandResult report = runPrism(args);
  if (report.exitCode != 0) {
    problem = firstError(report);
    return "";
  }
  const nlohmann::json shader = nlohmann::json::parse(report.out)["shaders"][0];
  nlohmann::json variants = nlohmann::json::array();
  for (const nlohmann::json& pass : shader["passes"]) {
    if (!pass["hasProgram"].get<bool>() || pass["variants"].empty()) continue;
    std::set<std::vector<std::string>> picked;
    const auto& list = pass["variants"];
    picked.insert(list.front().get<std::vector<std::string>>());
    picked.insert(list.back().get<std::vector<std::string>>());
    for (const auto& keywords : picked)
      variants.push_back({{"pass", pass["index"]}, {"lightMode", pass["lightMode"]}, {"keywords", keywords}});
  }
  nlohmann::json collection = {{"format", "prism-variant-collection"},
                               {"formatVersion", 1},
                               {"scenes", nlohmann::json::array()},
                               {"shaders", {{{"shader", shader["shader"]}, {"variants", variants}}}}};
  return collection.dump(2);
}

TEST(BuiltinShaders54, The59SurfaceShadersGenerateAndCompile) {
  REQUIRE_CORPUS(folder);
  const Corpus c = classify(folder);
  TempDir out;
  size_t compiled = 0, withGeneratedPasses = 0;
  std::string failures;
  for (size_t i = 0; i < c.surface.size(); ++i) {
    const std::string& file = c.surface[i];
    std::string problem;
    const std::string collection = samplingCollection({"-I", folder + "/CGIncludes"}, folder + "/" + file, problem);
    if (collection.empty()) {
      failures += "  " + file + ": " + problem + "\n";
      continue;
    }
    const std::string dir = out.str() + "/" + std::to_string(i);
    fs::create_directories(dir);
    writeFile(dir + "/sample.collection.json", collection);
    const CommandResult result = runPrism({"compile", "-I", folder + "/CGIncludes", "--no-cache", "-j", "2", "-q", "-O0",
                                           "--collection", dir + "/sample.collection.json", folder + "/" + file, "-o", dir});
    if (result.exitCode != 0) {
      failures += "  " + file + ": " + firstError(result) + "\n";
      continue;
    }
    ++compiled;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().string().find(".manifest.json") != std::string::npos &&
          readFileOrEmpty(entry.path().string()).find("\"from\": \"surface\"") != std::string::npos)
        ++withGeneratedPasses;
  }
  EXPECT_EQ(c.surface.size(), 59u);
  EXPECT_EQ(compiled, 59u) << compiled << " of " << c.surface.size() << " compiled; the others, with their first error:\n"
                           << failures;
  EXPECT_EQ(withGeneratedPasses, compiled);
}

// The legacy surface shaders people start from and a Standard surface shader, against the bundled
// library (no -I), sampled as above.
TEST(BuiltinShaders54, LegacySurfaceShadersCompileAgainstTheBundledLibrary) {
  REQUIRE_CORPUS(folder);
  TempDir out;
  std::string failures;
  for (const char* file : {"Normal-Diffuse.shader", "Normal-Bumped.shader", "Normal-Glossy.shader", "Alpha-Diffuse.shader",
                           "AlphaTest-Diffuse.shader",
                           "tests/golden/surface/standard.shader"}) {
    const std::string path = std::string(file).find('/') == std::string::npos ? folder + "/DefaultResourcesExtra/" + file
                                                                               : std::string(sourceDir()) + "/" + file;
    std::string problem;
    const std::string collection = samplingCollection({}, path, problem);
    if (collection.empty()) {
      failures += std::string("  ") + file + ": " + problem + "\n";
      continue;
    }
    writeFile(out.str() + "/sample.collection.json", collection);
    const CommandResult result = runPrism({"compile", "--no-cache", "-j", "2", "-q", "-O0", "--collection",
                                           out.str() + "/sample.collection.json", path, "-o", out.str()});
    if (result.exitCode != 0) failures += std::string("  ") + file + ": " + firstError(result) + "\n";
  }
  EXPECT_EQ(failures, "");
}

}  // namespace
}  // namespace prism::test
