// The compile pipeline end to end on real glslang, SPIRV-Tools and SPIRV-Cross.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "prism/io/atomic_file.h"
#include "prism/compiler/compile_pipeline.h"
#include "prism/manifest/content_hash.h"
#include "prism/manifest/manifest_writer.h"
#include "run_command.h"
#include "temp_dir.h"

namespace prism {
namespace {

namespace fs = std::filesystem;

const std::string kTutorial = "examples/tutorial/My First Lighting Shader.shader";

std::string source(const std::string& relative) { return std::string(test::sourceDir()) + "/" + relative; }

CompileOptions baseOptions() {
  CompileOptions options;
  options.includes.shaderlibDir = source("shaderlib");
  options.includes.includeDirs = {source("tests/fixtures/compile/extra")};
  options.jobs = 2;
  return options;
}

using test::TempDir;

std::vector<std::string> messages(const DiagnosticList& diagnostics) {
  std::vector<std::string> out;
  for (const Diagnostic& d : diagnostics) out.push_back(formatDiagnostic(d));
  return out;
}

std::string relativeTo(std::string text) {
  const std::string prefix = std::string(test::sourceDir()) + "/";
  for (size_t at; (at = text.find(prefix)) != std::string::npos;) text.erase(at, prefix.size());
  return text;
}

TEST(Compile, TutorialHasTwoBaseAndFiveAdditiveVariants) {
  DiagnosticList diagnostics;
  auto compiled = compileShader(source(kTutorial), baseOptions(), diagnostics);
  ASSERT_TRUE(compiled) << ::testing::PrintToString(messages(diagnostics));
  EXPECT_FALSE(diagnostics.hasErrors());
  const manifest::Manifest& m = compiled->manifest;
  ASSERT_EQ(m.passes.size(), 2u);
  EXPECT_EQ(m.passes[0].variants.size(), 2u);
  EXPECT_EQ(m.passes[1].variants.size(), 5u);
  EXPECT_EQ(compiled->stats.variants, 7u);
  EXPECT_EQ(compiled->stats.stagePrograms, 14u);
  EXPECT_EQ(m.passes[1].variants[3].keywords, std::vector<std::string>{"POINT_COOKIE"});
  for (const auto& [hash, spirv] : compiled->blobs) {
    DiagnosticList validation;
    EXPECT_TRUE(validateSpirv(spirv, {}, validation)) << hash;
    EXPECT_EQ(sha256Hex({reinterpret_cast<const char*>(spirv.data()), spirv.size() * 4}), hash);
  }
  // The additive pass reads cube and 2D cookies: its variants cannot share one layout.
  EXPECT_GT(m.passes[1].descriptorLayouts, 1u);
  EXPECT_EQ(m.passes[0].descriptorLayouts, 1u);
}

TEST(Compile, ReflectionAgreesWithSpirvCrossOnTheWrittenBlobs) {
  TempDir out;
  DiagnosticList diagnostics;
  auto compiled = compileShader(source(kTutorial), baseOptions(), diagnostics);
  ASSERT_TRUE(compiled && writeCompiledShader(*compiled, out.str(), diagnostics));
  for (const auto& [hash, blob] : compiled->manifest.blobs) {
    const std::string file = out.str() + "/" + manifest::blobFileName(hash);
    FILE* pipe = popen(("spirv-cross '" + file + "' --reflect 2>&1").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string text;
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
    ASSERT_EQ(pclose(pipe), 0) << "spirv-cross failed on " << file;
    const nlohmann::json theirs = nlohmann::json::parse(text);
    const StageReflection& ours = blob.reflection;
    ASSERT_EQ(theirs.value("ubos", nlohmann::json::array()).size(), ours.uniformBuffers.size());
    for (size_t b = 0; b < ours.uniformBuffers.size(); ++b) {
      const nlohmann::json& ubo = theirs["ubos"][b];
      const UniformBuffer& mine = ours.uniformBuffers[b];
      EXPECT_EQ(ubo["name"], mine.name);
      EXPECT_EQ(ubo["set"], mine.set);
      EXPECT_EQ(ubo["binding"], mine.binding);
      EXPECT_EQ(ubo["block_size"], mine.size);
      const nlohmann::json& members = theirs["types"][ubo["type"].get<std::string>()]["members"];
      ASSERT_EQ(members.size(), mine.members.size());
      for (size_t i = 0; i < members.size(); ++i) {
        EXPECT_EQ(members[i]["name"], mine.members[i].name);
        EXPECT_EQ(members[i]["offset"], mine.members[i].offset);
        EXPECT_EQ(members[i]["type"], mine.members[i].type);
      }
    }
    const nlohmann::json textures = theirs.value("textures", nlohmann::json::array());
    ASSERT_EQ(textures.size(), ours.textures.size());
    for (const nlohmann::json& t : textures) {
      auto mine = std::find_if(ours.textures.begin(), ours.textures.end(),
                               [&](const TextureBinding& x) { return x.name == t["name"]; });
      ASSERT_NE(mine, ours.textures.end()) << t.dump();
      EXPECT_EQ(t["set"], mine->set);
      EXPECT_EQ(t["binding"], mine->binding);
      EXPECT_EQ(t["type"] == "samplerCube", mine->dimension == "Cube");
    }
    for (const auto& [key, list] : {std::pair{"inputs", &ours.inputs}, std::pair{"outputs", &ours.outputs}}) {
      const nlohmann::json vars = theirs.value(key, nlohmann::json::array());
      ASSERT_EQ(vars.size(), list->size()) << key;
      for (const nlohmann::json& v : vars) {
        auto mine = std::find_if(list->begin(), list->end(), [&](const StageVariable& x) { return x.name == v["name"]; });
        ASSERT_NE(mine, list->end()) << v.dump();
        EXPECT_EQ(v["location"], mine->location);
        EXPECT_EQ(v["type"], mine->type);
      }
    }
  }
}

TEST(Compile, VertexInputsCarryTheirSemantics) {
  DiagnosticList diagnostics;
  auto compiled = compileShader(source(kTutorial), baseOptions(), diagnostics);
  ASSERT_TRUE(compiled);
  const std::string& vertex = compiled->manifest.passes[0].variants[0].vertexBlob;
  std::vector<std::string> semantics;
  for (const StageVariable& v : compiled->manifest.blobs.at(vertex).reflection.inputs) semantics.push_back(v.semantic);
  EXPECT_EQ(semantics, (std::vector<std::string>{"POSITION", "NORMAL", "TEXCOORD0"}));
}

TEST(Compile, OutputIsIdenticalForAnyThreadCount) {
  std::string first;
  for (unsigned jobs : {1u, 2u, 5u}) {
    TempDir out;
    CompileOptions options = baseOptions();
    options.jobs = jobs;
    DiagnosticList diagnostics;
    auto compiled = compileShader(source(kTutorial), options, diagnostics);
    ASSERT_TRUE(compiled && writeCompiledShader(*compiled, out.str(), diagnostics));
    std::string all = test::readFileOrEmpty(out.str() + "/" + manifestFileName(kTutorial));
    for (const auto& entry : fs::directory_iterator(out.str() + "/blobs"))
      all += entry.path().filename().string() + test::readFileOrEmpty(entry.path().string());
    if (first.empty()) first = all;
    EXPECT_EQ(all, first) << "differs with -j" << jobs;
  }
}

TEST(Compile, AFragmentOnlyKeywordDoesNotRecompileTheVertexStage) {
  DiagnosticList diagnostics;
  auto compiled = compileShader(source("tests/fixtures/compile/fragment-only-keyword.shader"), baseOptions(), diagnostics);
  ASSERT_TRUE(compiled) << ::testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(compiled->stats.variants, 4u);
  EXPECT_EQ(compiled->stats.stagePrograms, 8u);
  EXPECT_EQ(compiled->stats.uniqueStagePrograms, 6u);  // 2 vertex (BOTH_STAGES), 4 fragment
  const auto& variants = compiled->manifest.passes[0].variants;
  EXPECT_EQ(variants[0].vertexBlob, variants[1].vertexBlob);  // FRAGMENT_ONLY off / on
  EXPECT_NE(variants[0].fragmentBlob, variants[1].fragmentBlob);
  EXPECT_NE(variants[0].vertexBlob, variants[2].vertexBlob);
}

TEST(Compile, CacheHitsMissesAndCorruption) {
  TempDir cache;
  CompileOptions options = baseOptions();
  options.cacheDirectory = cache.str();
  DiagnosticList diagnostics;
  auto cold = compileShader(source(kTutorial), options, diagnostics);
  ASSERT_TRUE(cold);
  EXPECT_EQ(cold->stats.compiled, 14u);
  EXPECT_EQ(cold->stats.cacheHits, 0u);
  auto warm = compileShader(source(kTutorial), options, diagnostics);
  ASSERT_TRUE(warm);
  EXPECT_EQ(warm->stats.compiled, 0u);
  EXPECT_EQ(warm->stats.cacheHits, 14u);
  EXPECT_EQ(manifest::manifestText(warm->manifest), manifest::manifestText(cold->manifest));
  // Flip one byte in two entries and cut a third short: each is recompiled, never trusted.
  int damaged = 0;
  for (const auto& entry : fs::recursive_directory_iterator(cache.str())) {
    if (!entry.is_regular_file() || damaged == 3) continue;
    std::string bytes = test::readFileOrEmpty(entry.path().string());
    if (damaged < 2)
      bytes[bytes.size() / 2] ^= 0x5a;
    else
      bytes.resize(bytes.size() / 3);
    test::writeFile(entry.path().string(), bytes);
    ++damaged;
  }
  auto repaired = compileShader(source(kTutorial), options, diagnostics);
  ASSERT_TRUE(repaired);
  EXPECT_EQ(repaired->stats.compiled, 3u);
  EXPECT_EQ(repaired->stats.corruptCacheEntries, 3u);
  EXPECT_EQ(manifest::manifestText(repaired->manifest), manifest::manifestText(cold->manifest));
  auto again = compileShader(source(kTutorial), options, diagnostics);
  EXPECT_EQ(again->stats.compiled, 0u);
}

TEST(Compile, IncludesResolveRelativeThenIncludeDirsThenShaderlib) {
  DiagnosticList diagnostics;
  auto compiled = compileShader(source("tests/fixtures/compile/includes.shader"), baseOptions(), diagnostics);
  ASSERT_TRUE(compiled) << ::testing::PrintToString(messages(diagnostics));
  // The nested include's multi_compile counts, although no pragma is in the .shader file.
  EXPECT_EQ(compiled->stats.variants, 2u);
  EXPECT_EQ(compiled->manifest.passes[0].variants[1].keywords, std::vector<std::string>{"FROM_NESTED_INCLUDE"});
  std::set<std::string> read;
  for (const std::string& file : compiled->dependencies) read.insert(relativeTo(file));
  EXPECT_TRUE(read.count("tests/fixtures/compile/sub/relative.cginc"));
  EXPECT_TRUE(read.count("tests/fixtures/compile/sub/nested.cginc"));
  EXPECT_TRUE(read.count("tests/fixtures/compile/extra/from-include-dir.cginc"));
  EXPECT_TRUE(read.count("shaderlib/UnityCG.cginc"));
}

struct FailingCase {
  std::string shader;
  std::vector<std::string> expected;
};

TEST(Compile, FailuresAreReportedWhereTheyAre) {
  const std::string f = "tests/fixtures/compile/";
  const FailingCase cases[] = {
      {"error-in-include.shader",
       {f + "sub/broken.cginc:3:10: error: 'undefinedColor': unknown variable",
        // The 'return' type mismatch glslang adds on the same line is its cascade, not shown.
        f + "error-in-include.shader:5:4: note: in the vertex stage of pass #0 (LightMode ForwardBase), variant BROKEN"}},
      {"missing-include.shader",
       {f + "missing-include.shader:7:4: error: cannot find include 'does-not-exist.cginc' (searched " + f.substr(0, f.size() - 1) +
            ", " + f + "extra, shaderlib)",
        f + "missing-include.shader:4:4: note: in the vertex stage of pass #0, variant <no keywords defined>"}},
      {"include-cycle.shader",
       {f + "sub/cycle-b.cginc:1:1: error: include cycle: " + f + "include-cycle.shader -> " + f + "sub/cycle-a.cginc -> " +
            f + "sub/cycle-b.cginc -> " + f + "sub/cycle-a.cginc",
        f + "include-cycle.shader:4:4: note: in the vertex stage of pass #0, variant <no keywords defined>"}},
      {"no-entry-points.shader",
       {f + "no-entry-points.shader:4:4: error: the program has no '#pragma vertex NAME'",
        f + "no-entry-points.shader:4:4: error: the program has no '#pragma fragment NAME'"}},
      {"stage-mismatch.shader",
       {f + "stage-mismatch.shader:4:4: error: fragment input 'i.uv' at location 0 is vec3 but the vertex stage writes vec2",
        f + "stage-mismatch.shader:4:4: note: in pass #0, variant <no keywords defined>",
        f + "stage-mismatch.shader:4:4: error: fragment input 'i.extra' at location 1 is not written by the vertex stage",
        f + "stage-mismatch.shader:4:4: note: in pass #0, variant <no keywords defined>"}},
  };
  for (const FailingCase& c : cases) {
    DiagnosticList diagnostics;
    CompileOptions options = baseOptions();
    options.includes.includeDirs = {source(f + "extra")};
    EXPECT_FALSE(compileShader(source(f + c.shader), options, diagnostics)) << c.shader;
    diagnostics.sortByLocation();
    std::vector<std::string> actual;
    for (const std::string& m : messages(diagnostics)) actual.push_back(relativeTo(m));
    EXPECT_EQ(actual, c.expected) << c.shader;
  }
}

TEST(Compile, EmitWritesCrossCompiledSourcesNamedByStage) {
  TempDir out;
  CompileOptions options = baseOptions();
  options.emit = {"glsl", "glsl-gl", "msl", "hlsl"};
  DiagnosticList diagnostics;
  auto compiled = compileShader(source("tests/fixtures/compile/fragment-only-keyword.shader"), options, diagnostics);
  ASSERT_TRUE(compiled && writeCompiledShader(*compiled, out.str(), diagnostics));
  std::map<std::string, std::string> stageOf;
  for (const manifest::Pass& pass : compiled->manifest.passes)
    for (const manifest::Variant& variant : pass.variants) {
      stageOf[variant.vertexBlob] = "vert";
      stageOf[variant.fragmentBlob] = "frag";
    }
  ASSERT_EQ(stageOf.size(), compiled->blobs.size());
  for (const auto& [hash, blob] : compiled->blobs) {
    const std::string base = out.str() + "/blobs/" + hash + "." + stageOf[hash];
    const std::string vulkan = test::readFileOrEmpty(base + ".glsl");
    EXPECT_NE(vulkan.find("#version 450"), std::string::npos) << base;
    const std::string opengl = test::readFileOrEmpty(base + ".gl.glsl");
    EXPECT_NE(opengl.find("#version 450"), std::string::npos) << base;
    // Vulkan GLSL names descriptor sets; OpenGL GLSL has none.
    EXPECT_EQ(opengl.find("set = "), std::string::npos) << base;
    EXPECT_NE(test::readFileOrEmpty(base + ".msl").find("#include <metal_stdlib>"), std::string::npos);
    EXPECT_NE(test::readFileOrEmpty(base + ".hlsl").find("main("), std::string::npos);
  }
}

TEST(Compile, OptimizationLevelsAllValidateAndSizeIsSmallest) {
  std::map<OptimizationLevel, uint64_t> bytes;
  for (OptimizationLevel level : {OptimizationLevel::None, OptimizationLevel::Size, OptimizationLevel::Performance}) {
    CompileOptions options = baseOptions();
    options.optimize = level;
    DiagnosticList diagnostics;
    auto compiled = compileShader(source(kTutorial), options, diagnostics);
    ASSERT_TRUE(compiled) << optimizationLevelName(level);
    bytes[level] = compiled->stats.bytes;
  }
  EXPECT_LT(bytes[OptimizationLevel::Size], bytes[OptimizationLevel::None]);
  EXPECT_LT(bytes[OptimizationLevel::Size], bytes[OptimizationLevel::Performance]);
}

TEST(Compile, StripDebugRemovesNamesButKeepsReflection) {
  CompileOptions options = baseOptions();
  options.stripDebugInfo = true;
  DiagnosticList diagnostics;
  auto stripped = compileShader(source(kTutorial), options, diagnostics);
  auto plain = compileShader(source(kTutorial), baseOptions(), diagnostics);
  ASSERT_TRUE(stripped && plain);
  EXPECT_LT(stripped->stats.bytes, plain->stats.bytes);
  const std::string& blob = stripped->manifest.passes[0].variants[0].fragmentBlob;
  EXPECT_EQ(stripped->manifest.blobs.at(blob).reflection.uniformBuffers.at(0).members.at(0).name, "unity_ObjectToWorld");
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

std::string tinyShader(const std::string& name, const std::string& include) {
  return "Shader \"" + name + "\" { SubShader { Pass {\nCGPROGRAM\n#pragma vertex vert\n#pragma fragment frag\n" +
         include +
         "\nfloat4 vert (float4 p : POSITION) : SV_POSITION { return p; }\n"
         "float4 frag () : SV_TARGET { return Tint(); }\nENDCG\n} } }\n";
}

TEST(Build, ANoOpRebuildDoesNothingAndAnEditRebuildsOnlyWhatIncludesIt) {
  TempDir work, cache, out;
  const std::string a = work.str() + "/a.shader", b = work.str() + "/b.shader", common = work.str() + "/common.cginc";
  test::writeFile(common, "float4 Tint () { return float4(1, 0, 0, 1); }  // red\n");
  test::writeFile(a, tinyShader("A", "#include \"common.cginc\""));
  test::writeFile(b, tinyShader("B", "float4 Tint () { return 1; }"));
  CompileOptions options = baseOptions();
  options.cacheDirectory = cache.str();
  DiagnosticList diagnostics;
  for (const std::string& shader : {a, b}) {
    auto first = buildShader(shader, options, out.str(), diagnostics);
    ASSERT_TRUE(first) << ::testing::PrintToString(messages(diagnostics));
    EXPECT_FALSE(first->upToDate);
    EXPECT_EQ(first->stats.compiled, 2u);
    auto second = buildShader(shader, options, out.str(), diagnostics);
    ASSERT_TRUE(second);
    EXPECT_TRUE(second->upToDate);
  }
  EXPECT_TRUE(buildShader(a, options, out.str(), diagnostics)->dependencies.count(common));

  // A changed comment changes no preprocessed program: rebuilt, nothing compiled.
  test::writeFile(common, "float4 Tint () { return float4(1, 0, 0, 1); }  // scarlet\n");
  auto commented = buildShader(a, options, out.str(), diagnostics);
  EXPECT_FALSE(commented->upToDate);
  EXPECT_EQ(commented->stats.compiled, 0u);
  EXPECT_TRUE(buildShader(b, options, out.str(), diagnostics)->upToDate);

  // Real code changes recompile the fragment stage of the shader that includes it only.
  test::writeFile(common, "float4 Tint () { return float4(0, 1, 0, 1); }\n");
  auto edited = buildShader(a, options, out.str(), diagnostics);
  EXPECT_FALSE(edited->upToDate);
  EXPECT_EQ(edited->stats.compiled, 2u);  // the include is in both stages' text
  EXPECT_TRUE(buildShader(b, options, out.str(), diagnostics)->upToDate);

  // An output damaged or removed is rebuilt.
  fs::remove(out.str() + "/b.manifest.json");
  auto repaired = buildShader(b, options, out.str(), diagnostics);
  EXPECT_FALSE(repaired->upToDate);
  EXPECT_TRUE(fs::exists(out.str() + "/b.manifest.json"));
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

TEST(Shaderlib, EveryFileCompilesIncludedAloneInEveryLightVariant) {
  TempDir work;
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(source("shaderlib"))) {
    if (entry.path().extension() != ".cginc") continue;
    ++files;
    const std::string shader = work.str() + "/" + entry.path().stem().string() + ".shader";
    test::writeFile(shader, "Shader \"Alone\" { SubShader { Pass {\nCGPROGRAM\n#pragma vertex vert\n"
                            "#pragma fragment frag\n#pragma multi_compile_fwdadd\n#include \"" +
                                entry.path().filename().string() +
                                "\"\nfloat4 vert (float4 p : POSITION) : SV_POSITION { return p; }\n"
                                "float4 frag () : SV_TARGET { return 1; }\nENDCG\n} } }\n");
    DiagnosticList diagnostics;
    auto compiled = compileShader(shader, baseOptions(), diagnostics);
    EXPECT_TRUE(compiled) << entry.path() << ": " << ::testing::PrintToString(messages(diagnostics));
  }
  EXPECT_GE(files, 8u);
}

TEST(Shaderlib, TwoLightKeywordsAtOnceAreRefused) {
  TempDir work;
  const std::string shader = work.str() + "/two.shader";
  test::writeFile(shader, "Shader \"Two\" { SubShader { Pass {\nCGPROGRAM\n#pragma vertex vert\n#pragma fragment frag\n"
                          "#pragma multi_compile POINT\n#pragma multi_compile SPOT\n#include \"AutoLight.cginc\"\n"
                          "float4 vert (float4 p : POSITION) : SV_POSITION { return p; }\n"
                          "float4 frag () : SV_TARGET { return 1; }\nENDCG\n} } }\n");
  DiagnosticList diagnostics;
  EXPECT_FALSE(compileShader(shader, baseOptions(), diagnostics));
  ASSERT_TRUE(diagnostics.hasErrors());
  EXPECT_NE(diagnostics.items()[0].message.find("define at most one of DIRECTIONAL"), std::string::npos)
      << diagnostics.items()[0].message;
}

// `prism collect -o /dev/stdout` must write into the device, not rename a
// regular file over it.
TEST(AtomicFile, WritesIntoADeviceInsteadOfReplacingIt) {
  DiagnosticList diagnostics;
  EXPECT_TRUE(writeFileAtomically("/dev/null", "text", {"/dev/null", 0, 0}, diagnostics));
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_FALSE(std::filesystem::is_regular_file("/dev/null"));
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

// Keys leave out line markers and blank lines: an edit that only adds
// comments to a shared include compiles nothing, one that changes code does.
TEST(Compile, ACommentInASharedIncludeCompilesNothing) {
  TempDir folder, cache;
  const fs::path shader = fs::path(folder.str()) / "My First Lighting Shader.shader";
  const fs::path include = fs::path(folder.str()) / "My Lighting.cginc";
  fs::copy_file(source(kTutorial), shader);
  fs::copy_file(source("examples/tutorial/My Lighting.cginc"), include);
  CompileOptions options = baseOptions();
  options.cacheDirectory = cache.str();
  DiagnosticList diagnostics;
  const auto first = compileShader(shader.string(), options, diagnostics);
  ASSERT_TRUE(first) << ::testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(first->stats.compiled, first->stats.uniqueStagePrograms);

  const std::string original = test::readFileOrEmpty(include.string());
  test::writeFile(include.string(), "// A comment at the top\n\n/* and a block\n   comment */\n\n" + original + "\n// and at the end\n");
  const auto commented = compileShader(shader.string(), options, diagnostics);
  ASSERT_TRUE(commented) << ::testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(commented->stats.compiled, 0u);
  EXPECT_EQ(commented->stats.cacheHits, first->stats.uniqueStagePrograms);
  EXPECT_EQ(commented->blobs, first->blobs);

  // A real change to the code compiles the programs that include it.
  test::writeFile(include.string(), original + "\nfloat4 _UnusedByTheTest;\nfloat4 UsesIt() { return _UnusedByTheTest * 2; }\n");
  const auto edited = compileShader(shader.string(), options, diagnostics);
  ASSERT_TRUE(edited) << ::testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(edited->stats.compiled, first->stats.uniqueStagePrograms);
}

// A cached program's warnings are located in the text it was compiled from:
// after lines move, it is compiled again so its warning names the new line.
TEST(Compile, AWarningAfterMovedLinesNamesTheNewLine) {
  TempDir folder, cache;
  const fs::path shader = fs::path(folder.str()) / "warning.shader";
  const std::string original = test::readFileOrEmpty(source("tests/fixtures/compile/hlsl-warning.shader"));
  test::writeFile(shader.string(), original);
  CompileOptions options = baseOptions();
  options.cacheDirectory = cache.str();
  auto warningLines = [&] {
    DiagnosticList diagnostics;
    const auto compiled = compileShader(shader.string(), options, diagnostics);
    EXPECT_TRUE(compiled) << ::testing::PrintToString(messages(diagnostics));
    std::vector<int> lines;
    for (const Diagnostic& d : diagnostics)
      if (d.severity == Severity::Warning) lines.push_back(d.location.line);
    return std::make_pair(lines, compiled ? compiled->stats.compiled : 0);
  };
  const auto [before, compiledBefore] = warningLines();
  ASSERT_EQ(before, std::vector<int>{10});
  EXPECT_EQ(compiledBefore, 2u);
  const auto [again, compiledAgain] = warningLines();
  EXPECT_EQ(again, std::vector<int>{10});  // replayed from the cache
  EXPECT_EQ(compiledAgain, 0u);
  // Two comment lines inside the program, above the warning.
  const size_t at = original.find("\t\t\tfloat4 vert");
  ASSERT_NE(at, std::string::npos);
  test::writeFile(shader.string(), original.substr(0, at) + "\t\t\t// one\n\t\t\t// two\n" + original.substr(at));
  const auto [moved, compiledMoved] = warningLines();
  EXPECT_EQ(moved, std::vector<int>{12});
  EXPECT_EQ(compiledMoved, 2u);  // both stages parse frag() and warn (reported once); both compile again
}

}  // namespace
}  // namespace prism

namespace prism {
namespace {

// One build of several shaders runs all their steps on one pool; which shader
// a shared program counts as compiled in is the first of them in the order
// given, whatever thread finished first.
TEST(Build, ASharedProgramCountsAsCompiledInTheFirstShaderThatHasItForAnyThreadCount) {
  TempDir work;
  const std::string a = work.str() + "/a.shader", b = work.str() + "/b.shader", c = work.str() + "/c.shader",
                    broken = work.str() + "/broken.shader";
  test::writeFile(work.str() + "/common.cginc", "float4 Tint () { return float4(1, 0, 0, 1); }\n");
  test::writeFile(a, tinyShader("A", "#include \"common.cginc\""));
  test::writeFile(b, tinyShader("B", "float4 Tint () { return 1; }"));
  test::writeFile(c, tinyShader("C", "#include \"common.cginc\""));
  test::writeFile(broken, "Shader \"Broken\" { SubShader { Pass {\n");
  for (unsigned jobs : {1u, 2u, 5u}) {
    TempDir out;
    CompileOptions options = baseOptions();
    options.jobs = jobs;
    const std::vector<ShaderBuild> builds = buildShaders({c, broken, b, a}, options, out.str());
    ASSERT_EQ(builds.size(), 4u);
    ASSERT_TRUE(builds[0].result && builds[2].result && builds[3].result) << "-j" << jobs;
    EXPECT_FALSE(builds[1].result);
    EXPECT_TRUE(builds[1].diagnostics.hasErrors());
    // c and b: both stages (the include is in both stages' text); a: nothing, both are c's.
    const std::vector<std::pair<size_t, size_t>> expected = {{2, 0}, {0, 0}, {2, 0}, {0, 2}};
    for (size_t i : {0u, 2u, 3u}) {
      EXPECT_EQ(builds[i].result->stats.compiled, expected[i].first) << builds[i].path << " -j" << jobs;
      EXPECT_EQ(builds[i].result->stats.cacheHits, expected[i].second) << builds[i].path << " -j" << jobs;
      EXPECT_TRUE(fs::exists(out.str() + "/" + manifestFileName(builds[i].path)));
    }
  }
}

}  // namespace
}  // namespace prism
