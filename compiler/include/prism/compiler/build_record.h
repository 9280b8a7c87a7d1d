#pragma once
// The build record: what a build of a shader wrote, kept in the cache under
// everything that decides its outputs except the output folder, so that a
// build into a new folder (a clean build tree, a second target's folder) whose
// inputs are unchanged writes the same outputs from the cache, without
// parsing, preprocessing or looking up any program. It records,
// as the build stamp does, every file the build read with its size,
// modification time and SHA-256, and its warnings; then the manifest's text and,
// per blob, the cache key of a program that gave it (the blob's bytes come from
// that program's cache entry and must have the blob's hash). Any doubt (a
// changed file, an unreadable record, a blob not in the cache) means the
// normal build, which writes a new record.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/compiler/compile_cache.h"
#include "prism/compiler/compile_options.h"
#include "prism/compiler/compile_pipeline.h"

namespace prism {

// CACHE/records/<hash of everything besides the files read that decides the outputs>.json
std::string buildRecordPath(const std::string& cacheDirectory, const std::string& shaderPath,
                            const CompileOptions& options);

struct RecordedBuild {
  nlohmann::ordered_json inputs;       // the files read, as the stamp keeps them; all current
  std::set<std::string> dependencies;  // their names
  std::vector<Diagnostic> warnings;    // the build's warnings, each with its notes
  std::string manifestFile;            // NAME.manifest.json
  std::string manifestText;            // its bytes
  std::map<std::string, std::vector<uint32_t>> blobs;  // by hash, each checked against it
  CompileStats stats;  // variants, strippedVariants, stagePrograms, uniqueStagePrograms, blobs, bytes
};

// The recorded build, when every file it read is unchanged and every blob is
// in `cache`; nullopt otherwise.
std::optional<RecordedBuild> recordedBuild(const std::string& recordPath, const CompileCache& cache);

// Best effort, like the stamp. `inputs` as writeBuildStamp takes them;
// `compiled.blobKeys` names each blob's program.
void writeBuildRecord(const std::string& recordPath, const nlohmann::ordered_json& inputs,
                      const CompiledShader& compiled, const std::string& manifestFile,
                      const std::string& manifestText, const std::vector<Diagnostic>& warnings);

}  // namespace prism
