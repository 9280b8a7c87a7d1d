#include "prism/diagnostics/json_document.h"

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
  } catch (const nlohmann::json::exception& e) {
    // A number beyond a double's range (1e309) is out_of_range.406, not a parse_error.
    std::string message = e.what();
    if (const size_t at = message.find("] "); at != std::string::npos) message = message.substr(at + 2);
    diagnostics.error({path, 0, 0}, "invalid JSON: " + message);
    return std::nullopt;
  }
}

void JsonPathReader::error(const std::string& path, const std::string& message) {
  diagnostics_.error({file_, 0, 0}, (path.empty() ? "/" : path) + ": " + message);
  ++errors_;
}

void JsonPathReader::checkKeys(const nlohmann::json& object, const std::string& path,
                               std::initializer_list<const char*> known) {
  for (const auto& [key, value] : object.items()) {
    bool found = false;
    for (const char* k : known) found = found || key == k;
    if (!found) diagnostics_.warning({file_, 0, 0}, path + "/" + key + ": unknown key, ignored");
  }
}

bool JsonPathReader::isObject(const nlohmann::json& j, const std::string& path) {
  if (j.is_object()) return true;
  error(path, "expected an object");
  return false;
}

}  // namespace prism
