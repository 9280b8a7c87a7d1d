// The compile pipeline's steps one by one, and its inputs that must never
// abort: malformed stamps and cache entries, names that cannot be JSON.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "prism/io/atomic_file.h"
#include "prism/compiler/build_stamp.h"
#include "prism/compiler/compile_pipeline.h"
#include "prism/manifest/content_hash.h"
#include "prism/manifest/manifest_writer.h"
#include "prism/compiler/pipeline/compile_programs.h"
#include "prism/compiler/pipeline/dedupe_programs.h"
#include "prism/compiler/pipeline/link_stages.h"
#include "prism/compiler/pipeline/parse_and_expand.h"
#include "prism/compiler/pipeline/preprocess_stages.h"
#include "prism/compiler/pipeline/stage_jobs.h"
#include "prism/compiler/pipeline/unity_defines.h"
#include "run_command.h"
#include "temp_dir.h"

namespace prism {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string source(const std::string& relative) { return std::string(test::sourceDir()) + "/" + relative; }

const std::string kFragmentOnly = "tests/fixtures/compile/fragment-only-keyword.shader";

CompileOptions options() {
  CompileOptions o;
  o.includes.shaderlibDir = source("shaderlib");
  o.jobs = 2;
  return o;
}

std::vector<std::string> names(const std::vector<pipeline::PredefinedMacro>& macros) {
  std::vector<std::string> out;
  for (const auto& m : macros) out.push_back(m.name + "=" + m.value);
  return out;
}

TEST(UnityDefines, InTheDocumentedOrder) {
  pipeline::StageDefineInputs inputs;
  inputs.stage = ShaderStage::Fragment;
  inputs.target = "3.0";
  inputs.halfPrecision = true;
  inputs.keywords = {"POINT", "FOG_LINEAR"};
  EXPECT_EQ(names(pipeline::unityPredefinedMacros(inputs)),
            (std::vector<std::string>{"UNITY_VERSION=546", "SHADER_API_D3D11=1", "SHADER_API_DESKTOP=1", "UNITY_FORCE_CONCATENATE_MATRICES=1",
                                      "UNITY_SPECCUBE_BOX_PROJECTION=1", "UNITY_SPECCUBE_BLENDING=1", "UNITY_ENABLE_REFLECTION_BUFFERS=1",
                                      "UNITY_PBS_USE_BRDF1=1", "SHADER_TARGET=30", "UNITY_COLORSPACE_GAMMA=1", "PRISM_HALF_PRECISION=1", "SHADER_STAGE_FRAGMENT=1",
                                      "POINT=1", "FOG_LINEAR=1"}));
  EXPECT_EQ(pipeline::definePreamble({{"A", "1"}, {"B", "30"}}), "#define A 1\n#define B 30\n");
}

TEST(UnityDefines, LinearAndNoLightModeDefineNeither) {
  pipeline::StageDefineInputs inputs;
  inputs.colorSpace = scene::ColorSpace::Linear;
  EXPECT_EQ(names(pipeline::unityPredefinedMacros(inputs)),
            (std::vector<std::string>{"UNITY_VERSION=546", "SHADER_API_D3D11=1", "SHADER_API_DESKTOP=1", "UNITY_FORCE_CONCATENATE_MATRICES=1",
                                      "UNITY_SPECCUBE_BOX_PROJECTION=1", "UNITY_SPECCUBE_BLENDING=1", "UNITY_ENABLE_REFLECTION_BUFFERS=1",
                                      "UNITY_PBS_USE_BRDF1=1", "SHADER_TARGET=25", "SHADER_STAGE_VERTEX=1"}));
  EXPECT_EQ(pipeline::shaderTargetNumber("3.0"), "30");
  EXPECT_EQ(pipeline::shaderTargetNumber("4.5"), "45");
  EXPECT_EQ(pipeline::shaderTargetNumber("5"), "50");
  EXPECT_EQ(pipeline::shaderTargetNumber("gl"), "25");
}

// Runs the steps up to linking on `jobs` in the given order.
std::vector<pipeline::LinkedPass> linkInOrder(const pipeline::ExpandedShader& shader,
                                              const std::vector<pipeline::StageJob>& jobs, const CompileOptions& o,
                                              DiagnosticList& diagnostics) {
  using namespace pipeline;
  SourceFileCache files;
  const std::string path = source(kFragmentOnly);
  const auto preprocessed = preprocessStages({shader, jobs, path, o.includes, 2}, files, diagnostics);
  const DedupedPrograms deduped = dedupePrograms(shader, jobs, preprocessed, o);
  const CompiledPrograms compiled = compilePrograms({shader, jobs, preprocessed, deduped, 2}, o, files, diagnostics);
  return linkStages({shader, jobs, deduped, compiled}, o, diagnostics).passes;
}

// The fragment-only fixture, parsed and expanded, and its stage jobs.
struct PlannedShader {
  pipeline::ExpandedShader shader;
  std::vector<pipeline::StageJob> jobs;
};

PlannedShader planFragmentOnly(const CompileOptions& o) {
  DiagnosticList diagnostics;
  SourceFileCache files;
  auto shader = pipeline::parseAndExpand(source(kFragmentOnly), o, files, diagnostics);
  EXPECT_TRUE(shader && !diagnostics.hasErrors());
  if (!shader) return {};
  auto jobs = pipeline::planStageJobs(*shader, o);
  return {std::move(*shader), std::move(jobs)};
}

TEST(CompileSteps, StagesArePairedByKeyNotByJobOrder) {
  const CompileOptions o = options();
  DiagnosticList diagnostics;
  PlannedShader planned = planFragmentOnly(o);
  const pipeline::ExpandedShader* shader = &planned.shader;
  std::vector<pipeline::StageJob>& jobs = planned.jobs;
  ASSERT_EQ(jobs.size(), 8u);  // 4 variants x 2 stages
  const auto inOrder = linkInOrder(*shader, jobs, o, diagnostics);
  std::reverse(jobs.begin(), jobs.end());
  const auto reversed = linkInOrder(*shader, jobs, o, diagnostics);
  EXPECT_FALSE(diagnostics.hasErrors());
  ASSERT_EQ(inOrder.size(), 1u);
  ASSERT_EQ(reversed.size(), 1u);
  ASSERT_EQ(inOrder[0].variants.size(), 4u);
  for (size_t v = 0; v < 4; ++v) {
    EXPECT_EQ(reversed[0].variants[v].keywords, inOrder[0].variants[v].keywords);
    EXPECT_EQ(reversed[0].variants[v].vertexBlob, inOrder[0].variants[v].vertexBlob);
    EXPECT_EQ(reversed[0].variants[v].fragmentBlob, inOrder[0].variants[v].fragmentBlob);
  }
  // The fragment-only keyword shares the vertex program and changes the fragment one.
  EXPECT_EQ(inOrder[0].variants[0].vertexBlob, inOrder[0].variants[1].vertexBlob);
  EXPECT_NE(inOrder[0].variants[0].fragmentBlob, inOrder[0].variants[1].fragmentBlob);
}

TEST(CompileSteps, AVertexOutputTheFragmentStageDoesNotReadIsDropped) {
  TempDir out;
  const auto compiled = test::runPrism(
      {"compile", "--no-cache", source("tests/fixtures/compile/fragment-reads-output-by-keyword.shader"), "-o", out.str()});
  ASSERT_EQ(compiled.exitCode, 0) << compiled.err;
  const nlohmann::json manifest =
      nlohmann::json::parse(test::readFileOrEmpty(out.str() + "/fragment-reads-output-by-keyword.manifest.json"));
  const nlohmann::json& variants = manifest["passes"][0]["variants"];
  ASSERT_EQ(variants.size(), 2u);
  ASSERT_EQ(variants[0]["keywords"], nlohmann::json::array());
  ASSERT_EQ(variants[1]["keywords"], nlohmann::json::array({"READ_EXTRA"}));
  auto outputs = [&](const nlohmann::json& variant) {
    std::vector<std::string> names;
    for (const nlohmann::json& o : manifest["blobs"][variant["vertex"].get<std::string>()]["reflection"]["outputs"])
      names.push_back(o["name"].get<std::string>() + "@" + std::to_string(o["location"].get<int>()));
    return names;
  };
  // The shared vertex program became two blobs: one without `extra`, one with it.
  EXPECT_NE(variants[0]["vertex"], variants[1]["vertex"]);
  EXPECT_EQ(outputs(variants[0]), std::vector<std::string>{});
  EXPECT_EQ(outputs(variants[1]), std::vector<std::string>{"@entryPointOutput.extra@0"});
  // Only blobs some variant uses are written: the untrimmed program is READ_EXTRA's.
  EXPECT_EQ(manifest["blobs"].size(), 4u);
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(out.str() + "/blobs")) ++files;
  EXPECT_EQ(files, 4u);
}

TEST(CompileSteps, JobsAreOnePerVariantAndStageWithTheStageKeywords) {
  const auto jobs = planFragmentOnly(options()).jobs;
  ASSERT_EQ(jobs.size(), 8u);
  for (const pipeline::StageJob& job : jobs) {
    const bool fragmentOnlyDefined = job.preamble.find("#define FRAGMENT_ONLY 1\n") != std::string::npos;
    if (job.key.stage == ShaderStage::Vertex) {
      EXPECT_FALSE(fragmentOnlyDefined) << job.preamble;
    }
  }
  EXPECT_NE(jobs[3].preamble.find("#define FRAGMENT_ONLY 1\n"), std::string::npos) << jobs[3].preamble;
}

// Everything a malformed stamp can be: each only means a full build.
TEST(BuildStamp, AMalformedStampMeansARebuildNotAnAbort) {
  TempDir cache, out;
  CompileOptions o = options();
  o.cacheDirectory = cache.str();
  const std::string shader = source(kFragmentOnly);
  const std::string stamp = buildStampPath(cache.str(), shader, o, out.str());
  DiagnosticList diagnostics;
  ASSERT_TRUE(buildShader(shader, o, out.str(), diagnostics));
  ASSERT_TRUE(fs::exists(stamp));
  EXPECT_TRUE(upToDateBuild(stamp, out.str()));
  for (const char* text : {"", "not json", "[1, 2]", "{\"inputs\": 5, \"outputs\": {}}",
                           "{\"inputs\": {\"a\": 1}, \"outputs\": {}}", "{\"outputs\": {}}",
                           "{\"inputs\": {}, \"outputs\": {\"x.manifest.json\": null}}"}) {
    test::writeFile(stamp, text);
    EXPECT_FALSE(upToDateBuild(stamp, out.str())) << text;
    auto built = buildShader(shader, o, out.str(), diagnostics);
    ASSERT_TRUE(built) << text;
    EXPECT_FALSE(built->upToDate) << text;
  }
  EXPECT_FALSE(diagnostics.hasErrors());
}

// An entry whose own hash is right but whose reflection is not JSON, or not
// reflection: a miss, counted as corrupt, recompiled.
TEST(CompileCache, AnEntryWithMalformedReflectionIsCorruptNotAnAbort) {
  for (const char* reflection : {"{not json", "[]", "{\"stage\": 7}"}) {
    TempDir cache;
    CompileOptions o = options();
    o.cacheDirectory = cache.str();
    DiagnosticList diagnostics;
    ASSERT_TRUE(compileShader(source(kFragmentOnly), o, diagnostics));
    size_t rewritten = 0;
    for (const auto& entry : fs::recursive_directory_iterator(cache.str())) {
      if (!entry.is_regular_file() || entry.path().extension() != ".entry") continue;
      const std::string file = test::readFileOrEmpty(entry.path().string());
      const size_t keyEnd = file.find('\n', file.find('\n') + 1) + 1;  // the magic line, then the key's
      const size_t header = keyEnd + 65;                                   // then the hash and a newline
      uint64_t spirvBytes = 0;
      std::memcpy(&spirvBytes, file.data() + header, 8);
      const std::string payload = file.substr(header, 8 + spirvBytes) + reflection;
      test::writeFile(entry.path().string(), file.substr(0, keyEnd) + sha256Hex(payload) + "\n" + payload);
      ++rewritten;
    }
    ASSERT_GT(rewritten, 0u);
    auto again = compileShader(source(kFragmentOnly), o, diagnostics);
    ASSERT_TRUE(again) << reflection;
    EXPECT_EQ(again->stats.corruptCacheEntries, rewritten) << reflection;
    EXPECT_EQ(again->stats.cacheHits, 0u) << reflection;
    EXPECT_FALSE(diagnostics.hasErrors());
  }
}

// A stamp that records no output vouches for nothing: with its output folder
// gone, `{"inputs": {}, "outputs": {}}` must not make the build "up to date".
TEST(BuildStamp, AStampWithoutOutputsIsNotUpToDate) {
  TempDir cache, out;
  CompileOptions o = options();
  o.cacheDirectory = cache.str();
  const std::string shader = source(kFragmentOnly);
  DiagnosticList diagnostics;
  ASSERT_TRUE(buildShader(shader, o, out.str() + "/manifests", diagnostics));
  const std::string stamp = buildStampPath(cache.str(), shader, o, out.str() + "/manifests");
  test::writeFile(stamp, R"({"inputs": {}, "outputs": {}})");
  fs::remove_all(out.str() + "/manifests");
  EXPECT_FALSE(upToDateBuild(stamp, out.str() + "/manifests"));
  auto built = buildShader(shader, o, out.str() + "/manifests", diagnostics);
  ASSERT_TRUE(built);
  EXPECT_FALSE(built->upToDate);
  EXPECT_TRUE(fs::exists(out.str() + "/manifests"));
}

// Where an entry should be, a FIFO would block a plain read forever and a
// link to /dev/zero would fill memory: both are corrupt entries, recompiled.
TEST(CompileCache, AnEntryThatIsNotARegularFileIsCorruptAndNeverRead) {
  TempDir cache;
  CompileOptions o = options();
  o.cacheDirectory = cache.str();
  DiagnosticList diagnostics;
  ASSERT_TRUE(compileShader(source(kFragmentOnly), o, diagnostics));
  std::vector<std::string> entries;
  for (const auto& entry : fs::recursive_directory_iterator(cache.str()))
    if (entry.is_regular_file() && entry.path().extension() == ".entry") entries.push_back(entry.path().string());
  ASSERT_GE(entries.size(), 2u);
  for (size_t i = 0; i < entries.size(); ++i) {
    fs::remove(entries[i]);
    if (i % 2 == 0) {
      ASSERT_EQ(mkfifo(entries[i].c_str(), 0600), 0);
    } else {
      fs::create_symlink("/dev/zero", entries[i]);
    }
  }
  auto again = compileShader(source(kFragmentOnly), o, diagnostics);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->stats.corruptCacheEntries, entries.size());
  EXPECT_EQ(again->stats.cacheHits, 0u);
  EXPECT_FALSE(diagnostics.hasErrors());
}

// A valid entry copied over another's file passes every check of its own
// bytes: only the key it carries tells that it answers another program.
TEST(CompileCache, AnEntryOverwrittenWithAnotherValidEntryIsCorrupt) {
  TempDir cache;
  CompileOptions o = options();
  o.cacheDirectory = cache.str();
  DiagnosticList diagnostics;
  auto cold = compileShader(source(kFragmentOnly), o, diagnostics);
  ASSERT_TRUE(cold);
  std::vector<std::string> entries;
  for (const auto& entry : fs::recursive_directory_iterator(cache.str()))
    if (entry.is_regular_file() && entry.path().extension() == ".entry") entries.push_back(entry.path().string());
  std::sort(entries.begin(), entries.end());
  ASSERT_GE(entries.size(), 2u);
  // The first entry's bytes under the second's name, and the second's under the first's.
  const std::string first = test::readFileOrEmpty(entries[0]), second = test::readFileOrEmpty(entries[1]);
  ASSERT_NE(first, second);
  test::writeFile(entries[0], second);
  test::writeFile(entries[1], first);
  auto again = compileShader(source(kFragmentOnly), o, diagnostics);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->stats.corruptCacheEntries, 2u);
  EXPECT_EQ(again->stats.cacheHits, entries.size() - 2);
  EXPECT_EQ(manifest::manifestText(again->manifest), manifest::manifestText(cold->manifest));
  EXPECT_FALSE(diagnostics.hasErrors());
}

// JSON text is UTF-8: a shader whose file name is not gets a manifest whose
// `source` has U+FFFD for the invalid byte, instead of an abort or no manifest.
TEST(CompileSteps, AFileNameThatIsNotUtf8IsReplacedInTheManifestNotAnAbort) {
  TempDir work, out;
  const std::string shader = work.str() + "/bad\xff" "name.shader";
  test::writeFile(shader, test::readFileOrEmpty(source(kFragmentOnly)));
  DiagnosticList diagnostics;
  auto compiled = compileShader(shader, options(), diagnostics);
  ASSERT_TRUE(compiled);
  EXPECT_TRUE(writeCompiledShader(*compiled, out.str(), diagnostics));
  EXPECT_FALSE(diagnostics.hasErrors());
  const auto r = test::runPrism({"compile", "--no-cache", shader, "-o", out.str()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  const std::string text = test::readFileOrEmpty(out.str() + "/bad\xff" "name.manifest.json");
  const auto manifest = nlohmann::json::parse(text, nullptr, false);
  ASSERT_FALSE(manifest.is_discarded()) << text;
  EXPECT_EQ(manifest["source"], work.str() + "/bad\xef\xbf\xbd" "name.shader");
}

TEST(AtomicFile, AFileThatCannotBeWrittenIsADiagnosticAtTheGivenPlace) {
  DiagnosticList diagnostics;
  EXPECT_FALSE(writeFileAtomically("/no/such/folder/file.txt", "text", {"out", 0, 0}, diagnostics));
  ASSERT_EQ(diagnostics.items().size(), 1u);
  EXPECT_EQ(diagnostics.items()[0].location.file, "out");
  EXPECT_EQ(diagnostics.items()[0].message.find("cannot create '/no/such/folder/file.txt.tmp-"), 0u);
}

}  // namespace
}  // namespace prism
