#include "prism/io/read_file.h"

#include <fstream>
#include <sstream>

namespace prism {

std::optional<std::string> readSourceFile(const std::string& path, DiagnosticList& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error({path, 0, 0}, "cannot open file");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace prism
