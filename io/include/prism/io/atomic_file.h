#pragma once
// Writes a file so that readers see the old content or the new, never half:
// the bytes go to a temporary file beside it, which is then renamed.

#include <string>
#include <string_view>

#include "prism/diagnostics/diagnostic.h"

namespace prism {

// False, with an error at `at`, when the file cannot be written.
bool writeFileAtomically(const std::string& path, std::string_view content, const SourceLocation& at,
                         DiagnosticList& diagnostics);

// The same, except that a file already holding exactly `content` is left
// alone, keeping its modification time: a build tool then sees no change and
// reruns nothing that depends on it (a generated header, say).
bool writeFileAtomicallyIfChanged(const std::string& path, std::string_view content, const SourceLocation& at,
                                  DiagnosticList& diagnostics);

}  // namespace prism
