#include "prism/compiler/build_stamp.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "prism/io/atomic_file.h"
#include "prism/io/read_file.h"
#include "prism/manifest/content_hash.h"
#include "prism/diagnostics/json_text.h"
#include "build_key.h"
#include "file_records.h"
#include "stored_warnings.h"

namespace fs = std::filesystem;

namespace prism {

std::string buildStampPath(const std::string& cacheDirectory, const std::string& shaderPath,
                           const CompileOptions& options, const std::string& outputDirectory) {
  Sha256 h;
  addBuildKeyFields(h, shaderPath, options);
  h.field(fs::absolute(outputDirectory).lexically_normal().string());
  return cacheDirectory + "/stamps/" + h.finishHex() + ".json";
}

std::optional<StampedBuild> upToDateBuild(const std::string& stampPath, const std::string& outputDirectory) {
  DiagnosticList unreadable;  // no stamp, or an unreadable one: build
  const std::optional<std::string> text = readSourceFile(stampPath, unreadable);
  if (!text) return std::nullopt;
  const nlohmann::json stamp = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (!stamp.is_object() || !stamp.contains("inputs") || !stamp.contains("outputs")) return std::nullopt;
  // Every build writes at least its manifest: a stamp that names no output
  // cannot vouch for an output folder (which may not even exist).
  if (!stamp["outputs"].is_object() || stamp["outputs"].empty()) return std::nullopt;
  // Inputs are recorded with absolute or working-folder paths, outputs relative to the output folder.
  StampedBuild build;
  if (!allCurrent(stamp["inputs"], "", &build.dependencies)) return std::nullopt;
  if (!allCurrent(stamp["outputs"], outputDirectory, nullptr)) return std::nullopt;
  // A stamp of an older Prism has no warnings: build again, so they are known.
  std::optional<std::vector<Diagnostic>> warnings =
      stamp.contains("warnings") ? parseStoredWarnings(stamp["warnings"]) : std::nullopt;
  if (!warnings) return std::nullopt;
  build.warnings = std::move(*warnings);
  return build;
}

nlohmann::ordered_json buildInputRecords(const std::set<std::string>& files) { return fileRecords(files); }

std::map<std::string, std::string> writtenOutputs(const CompiledShader& compiled, const std::string& manifestFile,
                                                  const std::string& manifestText) {
  std::map<std::string, std::string> outputs{{manifestFile, sha256Hex(manifestText)}};
  for (const auto& [hash, spirv] : compiled.blobs) outputs[manifest::blobFileName(hash)] = hash;
  for (const auto& [file, text] : compiled.extraFiles) outputs[file] = sha256Hex(text);
  return outputs;
}

void writeBuildStamp(const std::string& stampPath, const nlohmann::ordered_json& inputs,
                     const std::string& outputDirectory, const std::map<std::string, std::string>& outputs,
                     const std::vector<Diagnostic>& warnings) {
  nlohmann::ordered_json stamp;
  stamp["inputs"] = inputs;
  // Every output with its hash: an edited or deleted output means a rebuild.
  nlohmann::ordered_json outputRecords = nlohmann::ordered_json::object();
  for (const auto& [relative, sha] : outputs)
    outputRecords[relative] = fileRecord((fs::path(outputDirectory) / relative).string(), sha);
  stamp["outputs"] = outputRecords;
  stamp["warnings"] = storedWarningsJson(warnings);
  std::error_code ignored;
  fs::create_directories(fs::path(stampPath).parent_path(), ignored);
  DiagnosticList unwritten;
  const std::string text = jsonText(stamp, 1);
  writeFileAtomically(stampPath, text, {stampPath, 0, 0}, unwritten);
}

}  // namespace prism
