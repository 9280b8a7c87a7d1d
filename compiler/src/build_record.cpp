#include "prism/compiler/build_record.h"

#include <filesystem>

#include "prism/compiler/pipeline/compile_programs.h"
#include "prism/diagnostics/json_text.h"
#include "prism/io/atomic_file.h"
#include "prism/io/read_file.h"
#include "prism/manifest/content_hash.h"
#include "build_key.h"
#include "file_records.h"
#include "stored_warnings.h"

namespace fs = std::filesystem;

namespace prism {
namespace {

// The record is one line with the SHA-256 of the rest, then the rest, JSON:
// a record cut short or damaged anywhere fails the hash, so no part of it is
// trusted alone.
constexpr size_t kHashLine = 65;

const char* const kStatNames[] = {"variants", "strippedVariants", "stagePrograms", "uniqueStagePrograms"};

size_t* statField(CompileStats& stats, const std::string& name) {
  if (name == "variants") return &stats.variants;
  if (name == "strippedVariants") return &stats.strippedVariants;
  if (name == "stagePrograms") return &stats.stagePrograms;
  return &stats.uniqueStagePrograms;
}

// A manifest's name as the record gives it must stay inside the output folder.
bool isPlainFileName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

}  // namespace

std::string buildRecordPath(const std::string& cacheDirectory, const std::string& shaderPath,
                            const CompileOptions& options) {
  Sha256 h;
  h.field("build record");
  addBuildKeyFields(h, shaderPath, options);
  return cacheDirectory + "/records/" + h.finishHex() + ".json";
}

std::optional<RecordedBuild> recordedBuild(const std::string& recordPath, const CompileCache& cache) {
  DiagnosticList unreadable;  // no record, or an unreadable one: the normal build
  const std::optional<std::string> file = readSourceFile(recordPath, unreadable);
  if (!file || file->size() < kHashLine || (*file)[kHashLine - 1] != '\n') return std::nullopt;
  const std::string_view body = std::string_view(*file).substr(kHashLine);
  if (file->compare(0, 64, sha256Hex(body)) != 0) return std::nullopt;
  const nlohmann::json record = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!record.is_object() || record.value("format", "") != "prism-build-record") return std::nullopt;
  for (const char* field : {"inputs", "stats", "blobs"})
    if (!record.contains(field) || !record[field].is_object()) return std::nullopt;
  for (const char* field : {"manifestFile", "manifest"})
    if (!record.contains(field) || !record[field].is_string()) return std::nullopt;
  if (!record.contains("warnings")) return std::nullopt;

  RecordedBuild build;
  // Every build reads at least its shader: a record that names no file vouches for nothing.
  if (record["inputs"].empty() || !allCurrent(record["inputs"], "", &build.dependencies)) return std::nullopt;
  build.inputs = record["inputs"];
  // A file modified just before the record was made has no time there (file_records.h), and was
  // hashed just now: the folder's stamp gets its time, so that no-ops there need not hash it.
  for (auto& [path, input] : build.inputs.items())
    if (!input.contains("modified")) input = fileRecord(path, input["sha256"].get<std::string>());
  std::optional<std::vector<Diagnostic>> warnings = parseStoredWarnings(record["warnings"]);
  if (!warnings) return std::nullopt;
  build.warnings = std::move(*warnings);
  for (const char* name : kStatNames) {
    const nlohmann::json& value = record["stats"].value(name, nlohmann::json());
    if (!value.is_number_unsigned()) return std::nullopt;
    *statField(build.stats, name) = value.get<size_t>();
  }
  build.manifestFile = record["manifestFile"].get<std::string>();
  if (!isPlainFileName(build.manifestFile)) return std::nullopt;
  build.manifestText = record["manifest"].get<std::string>();
  for (const auto& [hash, key] : record["blobs"].items()) {
    if (!manifest::isBlobHash(hash) || !key.is_string() || !manifest::isBlobHash(key.get<std::string>()))
      return std::nullopt;
    std::optional<std::vector<uint32_t>> spirv = cache.loadSpirv(key.get<std::string>());
    if (!spirv || sha256Hex(pipeline::spirvBytes(*spirv)) != hash) return std::nullopt;
    build.stats.bytes += spirv->size() * 4;
    build.blobs.emplace(hash, std::move(*spirv));
  }
  build.stats.blobs = build.blobs.size();
  return build;
}

void writeBuildRecord(const std::string& recordPath, const nlohmann::ordered_json& inputs,
                      const CompiledShader& compiled, const std::string& manifestFile,
                      const std::string& manifestText, const std::vector<Diagnostic>& warnings) {
  nlohmann::ordered_json record{{"format", "prism-build-record"}};
  record["inputs"] = inputs;
  record["warnings"] = storedWarningsJson(warnings);
  CompileStats stats = compiled.stats;
  nlohmann::ordered_json statsJson = nlohmann::ordered_json::object();
  for (const char* name : kStatNames) statsJson[name] = *statField(stats, name);
  record["stats"] = statsJson;
  nlohmann::ordered_json blobs = nlohmann::ordered_json::object();
  for (const auto& [hash, spirv] : compiled.blobs) {
    const auto key = compiled.blobKeys.find(hash);
    if (key == compiled.blobKeys.end()) return;  // a blob no program names: no record
    blobs[hash] = key->second;
  }
  record["blobs"] = blobs;
  record["manifestFile"] = manifestFile;
  record["manifest"] = manifestText;
  const std::string body = jsonText(record, 1);
  std::error_code ignored;
  fs::create_directories(fs::path(recordPath).parent_path(), ignored);
  DiagnosticList unwritten;
  writeFileAtomically(recordPath, sha256Hex(body) + "\n" + body, {recordPath, 0, 0}, unwritten);
}

}  // namespace prism
