// The build record (prism/compiler/build_record.h): a build into a new output
// folder whose inputs are unchanged writes the outputs from the cache, without
// preprocessing or compiling, byte for byte as the build that made them; an
// edited include, or a record that is damaged in any way, means the normal build.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/compiler/build_record.h"
#include "prism/compiler/build_stamp.h"
#include "prism/compiler/compile_pipeline.h"
#include "prism/compiler/source_files.h"
#include "prism/manifest/content_hash.h"
#include "run_command.h"
#include "temp_dir.h"

namespace prism {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

const std::string kTutorialFolder = "examples/tutorial";
const std::string kTutorialShader = "My First Lighting Shader.shader";
const std::string kTutorialInclude = "My Lighting.cginc";

std::string source(const std::string& relative) { return std::string(test::sourceDir()) + "/" + relative; }

// Every file under `folder`, by its path relative to it, with its bytes.
std::map<std::string, std::string> filesIn(const std::string& folder) {
  std::map<std::string, std::string> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), folder).string()] = test::readFileOrEmpty(entry.path().string());
  return files;
}

// The files that differ between two folders, or are in one only: empty when
// the folders hold the same bytes (names only, so a failure stays readable).
std::vector<std::string> differences(const std::string& a, const std::string& b) {
  const auto inA = filesIn(a), inB = filesIn(b);
  std::vector<std::string> out;
  for (const auto& [name, bytes] : inA)
    if (!inB.count(name) || inB.at(name) != bytes) out.push_back(name);
  for (const auto& [name, bytes] : inB)
    if (!inA.count(name)) out.push_back(name);
  return out;
}

using NoFiles = std::vector<std::string>;

// The tutorial shader and its include, copied where a test may edit them.
struct Tutorial {
  TempDir work;
  std::string shader = work.str() + "/" + kTutorialShader;
  std::string include = work.str() + "/" + kTutorialInclude;
  std::string cache = work.str() + "/cache";
  Tutorial() {
    fs::copy_file(source(kTutorialFolder + "/" + kTutorialShader), shader);
    fs::copy_file(source(kTutorialFolder + "/" + kTutorialInclude), include);
  }
  std::string out(const std::string& name) const { return work.str() + "/" + name; }
  CompileOptions options() const {
    CompileOptions o;
    o.includes.shaderlibDir = source("shaderlib");
    o.jobs = 2;
    o.cacheDirectory = cache;
    return o;
  }
  std::optional<BuildResult> build(const std::string& outName, const CompileOptions& o) const {
    DiagnosticList diagnostics;
    auto result = buildShader(shader, o, out(outName), diagnostics);
    EXPECT_FALSE(diagnostics.hasErrors()) << outName;
    return result;
  }
};

TEST(BuildRecord, ANewOutputFolderIsWrittenFromTheCacheWithoutPreprocessingByteForByte) {
  Tutorial t;
  auto compile = [&](const std::string& out) {
    const auto r = test::runPrism({"compile", "--json", "--cache", t.cache, t.shader, "-o", t.out(out), "--depfile",
                                   t.out(out + ".d")});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out)["shaders"][0];
  };
  const auto cold = compile("cold");
  EXPECT_EQ(cold["fromRecord"], false);
  EXPECT_EQ(cold["compiled"], 14);
  EXPECT_GT(cold["preprocessed"].get<int>(), 0);

  const auto warm = compile("warm");
  EXPECT_EQ(warm["fromRecord"], true);
  EXPECT_EQ(warm["upToDate"], false);
  EXPECT_EQ(warm["preprocessed"], 0);
  EXPECT_EQ(warm["compiled"], 0);
  EXPECT_EQ(warm["cacheHits"], 0);  // no program is looked up
  for (const char* same : {"variants", "strippedVariants", "stagePrograms", "uniqueStagePrograms", "blobs", "bytes"})
    EXPECT_EQ(warm[same], cold[same]) << same;
  EXPECT_EQ(differences(t.out("warm"), t.out("cold")), NoFiles{});
  // The depfile lists the same files, the recorded ones.
  std::string expected = test::readFileOrEmpty(t.out("cold.d"));
  expected.replace(expected.find("/cold/"), 6, "/warm/");
  EXPECT_EQ(test::readFileOrEmpty(t.out("warm.d")), expected);

  // The build from the record stamped its folder: a no-op there.
  const auto again = compile("warm");
  EXPECT_EQ(again["upToDate"], true);
}

// A vertex blob the linker rebuilt without an output its fragment stage does
// not read is no compiled program's: the cache keeps it too, so the record
// names it and a new folder still comes from the record, byte for byte.
TEST(BuildRecord, AVertexBlobWithoutUnreadOutputsComesFromTheRecordToo) {
  TempDir work;
  const std::string shader = source("tests/fixtures/compile/fragment-reads-output-by-keyword.shader");
  auto compile = [&](const std::string& out) {
    const auto r = test::runPrism({"compile", "--json", "--cache", work.str() + "/cache", shader, "-o", work.str() + "/" + out});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out)["shaders"][0];
  };
  EXPECT_EQ(compile("cold")["fromRecord"], false);
  const auto warm = compile("warm");
  EXPECT_EQ(warm["fromRecord"], true);
  EXPECT_EQ(warm["preprocessed"], 0);
  EXPECT_EQ(differences(work.str() + "/warm", work.str() + "/cold"), NoFiles{});
  EXPECT_EQ(warm["blobs"], 4);  // the trimmed vertex blob, the whole one and two fragments
}

// A file modified just before a build is recorded without its time (it could
// change again within the file system's granularity); once it is older, the
// stamp a build from the record writes has the time, so a no-op there need
// not hash the file.
TEST(BuildRecord, TheStampWrittenFromARecordHasTheTimesTheRecordLacked) {
  Tutorial t;
  const CompileOptions o = t.options();
  // A time ahead of the clock is as new as it gets, however long the build takes.
  fs::last_write_time(t.shader, fs::file_time_type::clock::now() + std::chrono::hours(1));
  ASSERT_TRUE(t.build("first", o));
  const auto recorded = nlohmann::json::parse(test::readFileOrEmpty(buildRecordPath(t.cache, t.shader, o)).substr(65));
  ASSERT_FALSE(recorded["inputs"][t.shader].contains("modified"));
  fs::last_write_time(t.shader, fs::file_time_type::clock::now() - std::chrono::hours(1));
  ASSERT_TRUE(t.build("second", o)->fromRecord);
  const auto stamp = nlohmann::json::parse(test::readFileOrEmpty(buildStampPath(t.cache, t.shader, o, t.out("second"))));
  EXPECT_TRUE(stamp["inputs"][t.shader].contains("modified")) << stamp["inputs"][t.shader];
  EXPECT_TRUE(t.build("second", o)->upToDate);
}

// Stamps and records keep each source as it was read, not as it is when the
// build ends: an edit while a build runs leaves its stamp stale.
TEST(BuildRecord, ASourceEditedAfterItWasReadMakesTheStampStale) {
  TempDir work;
  const std::string file = work.str() + "/a.cginc", out = work.str() + "/out", stamp = work.str() + "/stamp.json";
  test::writeFile(file, "// as read\n");
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::hours(1));
  SourceFileCache files;
  ASSERT_TRUE(files.read(file));
  const nlohmann::ordered_json records = files.readRecords();
  EXPECT_EQ(records[file]["sha256"], sha256Hex("// as read\n"));
  EXPECT_TRUE(records[file].contains("modified"));
  fs::create_directories(out);
  test::writeFile(out + "/x.manifest.json", "{}");
  const std::map<std::string, std::string> outputs{{"x.manifest.json", sha256Hex("{}")}};
  writeBuildStamp(stamp, records, out, outputs, {});
  EXPECT_TRUE(upToDateBuild(stamp, out));
  test::writeFile(file, "// as edited meanwhile\n");
  writeBuildStamp(stamp, records, out, outputs, {});  // written at the end of the build
  EXPECT_FALSE(upToDateBuild(stamp, out));
}

TEST(BuildRecord, EmittedSourcesComeOutTheSame) {
  Tutorial t;
  CompileOptions o = t.options();
  o.emit = {"glsl", "msl"};
  ASSERT_FALSE(t.build("cold", o)->fromRecord);
  const auto warm = t.build("warm", o);
  ASSERT_TRUE(warm);
  EXPECT_TRUE(warm->fromRecord);
  EXPECT_EQ(differences(t.out("warm"), t.out("cold")), NoFiles{});
  const auto files = filesIn(t.out("warm"));
  size_t emitted = 0;
  for (const auto& [name, text] : files) emitted += name.find(".msl") != std::string::npos ? 1 : 0;
  EXPECT_EQ(emitted, warm->stats.blobs);
}

// An include edited after the record was made: the normal build, which finds
// that a comment changed no program and a line of code one; then a new record.
TEST(BuildRecord, AnEditedIncludeMeansTheNormalBuild) {
  Tutorial t;
  const CompileOptions o = t.options();
  ASSERT_FALSE(t.build("first", o)->fromRecord);
  ASSERT_TRUE(t.build("second", o)->fromRecord);

  test::writeFile(t.include, test::readFileOrEmpty(t.include) + "// a comment at the end\n");
  const auto commented = t.build("commented", o);
  ASSERT_TRUE(commented);
  EXPECT_FALSE(commented->fromRecord);
  EXPECT_GT(commented->stats.preprocessed, 0u);
  EXPECT_EQ(commented->stats.compiled, 0u);
  EXPECT_EQ(differences(t.out("commented"), t.out("first")), NoFiles{});
  EXPECT_TRUE(t.build("commented-again", o)->fromRecord);  // the normal build wrote a new record

  const std::string text = test::readFileOrEmpty(t.include);
  const size_t at = text.find("return UNITY_BRDF_PBS(");
  ASSERT_NE(at, std::string::npos);
  test::writeFile(t.include, text.substr(0, at) + "albedo *= 0.5;\n\t" + text.substr(at));
  const auto edited = t.build("edited", o);
  ASSERT_TRUE(edited);
  EXPECT_FALSE(edited->fromRecord);
  EXPECT_GT(edited->stats.compiled, 0u);
  const auto fromRecord = t.build("edited-again", o);
  EXPECT_TRUE(fromRecord->fromRecord);
  EXPECT_EQ(fromRecord->stats.compiled, 0u);
  CompileOptions uncached = o;
  uncached.cacheDirectory.reset();
  ASSERT_TRUE(t.build("uncached", uncached));
  EXPECT_EQ(differences(t.out("edited-again"), t.out("uncached")), NoFiles{});
  EXPECT_EQ(differences(t.out("edited"), t.out("uncached")), NoFiles{});
}

// Every way a record can be wrong: each is the normal build, with the same
// outputs, no error and nothing written outside the output folder.
TEST(BuildRecord, ADamagedRecordMeansTheNormalBuild) {
  Tutorial t;
  const CompileOptions o = t.options();
  ASSERT_TRUE(t.build("reference", o));
  const std::string reference = t.out("reference");
  const std::string record = buildRecordPath(t.cache, t.shader, o);
  const std::string good = test::readFileOrEmpty(record);
  ASSERT_GT(good.size(), 65u);
  const nlohmann::json goodBody = nlohmann::json::parse(good.substr(65));
  auto rehashed = [](const nlohmann::json& body) {
    const std::string text = body.dump(1);
    return sha256Hex(text) + "\n" + text;
  };
  nlohmann::json escaping = goodBody;
  escaping["manifestFile"] = "../escaped.manifest.json";
  nlohmann::json noInputs = goodBody;
  noInputs["inputs"] = nlohmann::json::object();
  nlohmann::json badStats = goodBody;
  badStats["stats"]["variants"] = -1;
  ASSERT_TRUE(goodBody["inputs"].contains(t.shader));
  nlohmann::json changedInput = goodBody;
  changedInput["inputs"][t.shader]["sha256"] = std::string(64, '0');
  changedInput["inputs"][t.shader].erase("modified");
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 1;

  const std::map<std::string, std::string> damaged = {
      {"empty", ""},
      {"truncated", good.substr(0, good.size() / 2)},
      {"a flipped byte", flipped},
      {"not JSON", rehashed(nlohmann::json::array()).substr(0, 65) + "not json"},
      {"an array", rehashed(nlohmann::json::array())},
      {"no format", rehashed(nlohmann::json{{"inputs", goodBody["inputs"]}})},
      {"a manifest outside the folder", rehashed(escaping)},
      {"no inputs", rehashed(noInputs)},
      {"a negative count", rehashed(badStats)},
      {"an input that changed", rehashed(changedInput)},
  };
  size_t n = 0;
  for (const auto& [what, text] : damaged) {
    test::writeFile(record, text);
    const std::string out = "out-" + std::to_string(n++);
    const auto built = t.build(out, o);
    ASSERT_TRUE(built) << what;
    EXPECT_FALSE(built->fromRecord) << what;
    EXPECT_EQ(differences(t.out(out), reference), NoFiles{}) << what;
  }
  EXPECT_FALSE(fs::exists(t.out("escaped.manifest.json")));

  // The record intact, but a blob's cache entry gone: the normal build, which compiles that program again.
  test::writeFile(record, good);
  const std::string key = goodBody["blobs"].begin().value().get<std::string>();
  ASSERT_TRUE(fs::remove(t.cache + "/" + key.substr(0, 2) + "/" + key + ".entry"));
  const auto missingBlob = t.build("missing-blob", o);
  ASSERT_TRUE(missingBlob);
  EXPECT_FALSE(missingBlob->fromRecord);
  EXPECT_EQ(missingBlob->stats.compiled, 1u);
  EXPECT_EQ(differences(t.out("missing-blob"), reference), NoFiles{});
  EXPECT_TRUE(t.build("whole-again", o)->fromRecord);
}

// The record's key holds every option that changes the outputs: a build
// stripped to a collection has its own record, and --shard neither reads nor
// writes one (it writes no manifest).
TEST(BuildRecord, CollectionsHaveTheirOwnRecordAndShardsUseNone) {
  Tutorial t;
  const CompileOptions full = t.options();
  CompileOptions stripped = full;
  stripped.keepOnly.emplace();
  stripped.keepOnly->addVariant("Custom/My First Lighting Shader", kTutorialShader, {1, "ForwardAdd", {"POINT"}});
  ASSERT_FALSE(t.build("full", full)->fromRecord);
  const auto strippedFirst = t.build("stripped", stripped);
  ASSERT_TRUE(strippedFirst);
  EXPECT_FALSE(strippedFirst->fromRecord);
  EXPECT_GT(strippedFirst->stats.strippedVariants, 0u);
  const auto strippedAgain = t.build("stripped-again", stripped);
  EXPECT_TRUE(strippedAgain->fromRecord);
  EXPECT_EQ(strippedAgain->stats.strippedVariants, strippedFirst->stats.strippedVariants);
  EXPECT_EQ(differences(t.out("stripped-again"), t.out("stripped")), NoFiles{});
  const auto fullAgain = t.build("full-again", full);
  EXPECT_TRUE(fullAgain->fromRecord);
  EXPECT_EQ(differences(t.out("full-again"), t.out("full")), NoFiles{});

  CompileOptions shard = full;
  shard.shard = ShardSelection{1, 1};
  const auto sharded = t.build("shard", shard);
  ASSERT_TRUE(sharded);
  EXPECT_FALSE(sharded->fromRecord);
  EXPECT_EQ(sharded->stats.cacheHits, sharded->stats.uniqueStagePrograms);
  EXPECT_FALSE(fs::exists(t.out("shard")));
}

}  // namespace
}  // namespace prism
