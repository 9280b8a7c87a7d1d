#pragma once
// Reads a manifest's JSON back into the model. Every problem is an error
// named by its JSON path ("m.manifest.json: error: /passes/0/renderState/zTest:
// expected Less, Greater, ... or a [_Property]"); nothing throws.

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "prism/diagnostics/diagnostic.h"
#include "prism/manifest/manifest.h"

namespace prism::manifest {

// `where` names the manifest in diagnostics (a path, or "embedded NAME").
std::optional<Manifest> parseManifest(std::string_view text, const std::string& where, DiagnosticList& diagnostics);

// One blob's reflection alone, as reflectionJson writes it (the compile cache).
std::optional<StageReflection> parseReflection(std::string_view text, const std::string& where,
                                               DiagnosticList& diagnostics);

}  // namespace prism::manifest
