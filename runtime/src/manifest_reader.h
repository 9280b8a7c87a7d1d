#pragma once
// The runtime's one reader of manifest JSON (embedded, on disk, or from a
// provider all come here). The typed manifest model (manifest/, its
// parseManifest) is meant to replace this file; nothing else in the runtime
// reads manifest keys.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/diagnostics/diagnostic.h"
#include "prism/runtime/shader_library.h"

namespace prism::runtime {

// A blob's SPIR-V by hash, already checked against the hash; nullopt when missing.
using BlobSource = std::function<std::optional<std::vector<uint32_t>>(const std::string& hash)>;

// Every problem is one diagnostic at `where`; nothing throws.
std::optional<LoadedShader> readManifestJson(const nlohmann::json& manifest, const std::string& where,
                                             const BlobSource& blobs, DiagnosticList& diagnostics);

}  // namespace prism::runtime
