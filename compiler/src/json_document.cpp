#include "prism/compiler/json_document.h"

namespace prism {

std::optional<nlohmann::json> parseJsonDocument(const std::string& text, const std::string& path,
                                                DiagnosticList& diagnostics) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // The byte offset as a line and column.
    int line = 1, column = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string message = e.what();
    if (const size_t at = message.find("syntax error"); at != std::string::npos) message = message.substr(at);
    diagnostics.error({path, line, column}, "invalid JSON: " + message);
    return std::nullopt;
  }
}

}  // namespace prism
