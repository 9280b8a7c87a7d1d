#pragma once
// JSON input files (scenes, variant collections): a syntax error becomes a
// diagnostic at the line and column where the parser stopped.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "prism/diagnostics/diagnostic.h"

namespace prism {

std::optional<nlohmann::json> parseJsonDocument(const std::string& text, const std::string& path,
                                                DiagnosticList& diagnostics);

}  // namespace prism
