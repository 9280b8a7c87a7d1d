#pragma once
// The no-op check of buildShader: a stamp in the cache per shader, options and
// output folder, recording the SHA-256 of every file the last build read and
// of every output it wrote, with its size and modification time, and the
// warnings it gave. When all still match, nothing needs doing (and the
// warnings are shown again); a file whose size and time are unchanged is not
// hashed again. An unreadable or stale stamp only means a full build.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/compiler/compile_options.h"
#include "prism/compiler/compile_pipeline.h"

namespace prism {

// CACHE/stamps/<hash of everything besides the files read that decides the
// outputs, and the output folder>.json
std::string buildStampPath(const std::string& cacheDirectory, const std::string& shaderPath,
                           const CompileOptions& options, const std::string& outputDirectory);

struct StampedBuild {
  std::set<std::string> dependencies;  // the files the stamped build read
  std::vector<Diagnostic> warnings;    // its warnings, each with its notes
};

// The stamped build, when each input and output still has its recorded hash;
// nullopt when there is no stamp, it cannot be read, or anything changed.
std::optional<StampedBuild> upToDateBuild(const std::string& stampPath, const std::string& outputDirectory);

// Files as stamps and build records keep the inputs of a build, each hashed
// now with its size and modification time: {"PATH": {"sha256", "size",
// "modified"}, ...}. (The sources a build reads are recorded as it reads them:
// SourceFileCache::readRecords.)
nlohmann::ordered_json buildInputRecords(const std::set<std::string>& files);

// What a build wrote into its output folder: each file, relative to the
// folder, with the SHA-256 of its bytes.
std::map<std::string, std::string> writtenOutputs(const CompiledShader& compiled, const std::string& manifestFile,
                                                  const std::string& manifestText);

// Best effort, like the cache: a stamp that cannot be written only costs a
// rebuild. `inputs` as buildInputRecords and SourceFileCache::readRecords give them.
void writeBuildStamp(const std::string& stampPath, const nlohmann::ordered_json& inputs,
                     const std::string& outputDirectory, const std::map<std::string, std::string>& outputs,
                     const std::vector<Diagnostic>& warnings);

}  // namespace prism
