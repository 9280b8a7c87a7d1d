#pragma once
// Reads a whole input file; a failure is a diagnostic, never an exception.

#include <optional>
#include <string>

#include "prism/diagnostics/diagnostic.h"

namespace prism {

// The whole file, or nullopt with "cannot open file" at `path`.
std::optional<std::string> readSourceFile(const std::string& path, DiagnosticList& diagnostics);

}  // namespace prism
