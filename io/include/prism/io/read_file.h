#pragma once
// Reading a whole input file, with the problem reported where the file is.

#include <optional>
#include <string>

#include "prism/diagnostics/diagnostic.h"

namespace prism {

// The whole file, or nullopt with "cannot open file" at `path`.
std::optional<std::string> readSourceFile(const std::string& path, DiagnosticList& diagnostics);

}  // namespace prism
