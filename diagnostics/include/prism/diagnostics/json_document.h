#pragma once
// JSON input files (scenes, variant collections): a syntax error becomes a
// diagnostic at the line and column where the parser stopped.

#include <initializer_list>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "prism/diagnostics/diagnostic.h"

namespace prism {

std::optional<nlohmann::json> parseJsonDocument(const std::string& text, const std::string& path,
                                                DiagnosticList& diagnostics);

// Reads a parsed document with the JSON path of each value, so every problem
// names where it is: "file: error: /shaders/0/pass: expected a pass index".
// Formats add their own value readers on top.
class JsonPathReader {
 public:
  JsonPathReader(std::string file, DiagnosticList& diagnostics) : file_(std::move(file)), diagnostics_(diagnostics) {}

  bool ok() const { return errors_ == 0; }
  const std::string& file() const { return file_; }

  void error(const std::string& path, const std::string& message);
  // Warns about keys the format does not have: a typo must not pass silently.
  void checkKeys(const nlohmann::json& object, const std::string& path, std::initializer_list<const char*> known);
  bool isObject(const nlohmann::json& j, const std::string& path);

 private:
  std::string file_;
  DiagnosticList& diagnostics_;
  int errors_ = 0;
};

}  // namespace prism
