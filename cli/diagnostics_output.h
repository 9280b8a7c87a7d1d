#pragma once
// Writes diagnostics for people, as clang does: `file:line:col: error: message`,
// then the source line and a caret under the column (`^~~~` over the token
// there), in colour when asked; or as JSON.

#include <ostream>
#include <string>

#include "prism/diagnostics/diagnostic.h"

namespace prism::cli {

enum class DiagnosticsFormat { Text, Json };
enum class ColorChoice { Auto, Always, Never };

// Parses the value of --diagnostics-format; false when it is neither.
bool parseDiagnosticsFormat(const std::string& text, DiagnosticsFormat& format);
// Parses the value of --color: auto, always or never; false otherwise.
bool parseColorChoice(const std::string& text, ColorChoice& choice);
// Whether to colour what goes to file descriptor `fd`: always, never, or (auto)
// when it is a terminal and NO_COLOR is unset or empty (no-color.org).
bool colorFor(ColorChoice choice, int fd);

struct DiagnosticsStyle {
  DiagnosticsFormat format = DiagnosticsFormat::Text;
  bool color = false;
  bool sourceLines = true;  // the line and a caret under each located diagnostic
};

void writeDiagnostics(std::ostream& out, const DiagnosticList& diagnostics, const DiagnosticsStyle& style);

}  // namespace prism::cli
