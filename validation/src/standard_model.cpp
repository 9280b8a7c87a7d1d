#include "prism/validation/standard_model.h"

#include <filesystem>
#include <regex>
#include <set>
#include <vector>

namespace prism::validation {
namespace {

namespace fs = std::filesystem;

bool insideFolder(const std::string& file, const std::string& folder) {
  if (folder.empty()) return false;
  std::error_code ignored;
  const std::string f = fs::weakly_canonical(file, ignored).string();
  const std::string d = fs::weakly_canonical(folder, ignored).string();
  return f.size() > d.size() && f.compare(0, d.size(), d) == 0 && f[d.size()] == '/';
}

// The text with // and /* */ comments removed, so a commented-out call does not count.
std::string withoutComments(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
      out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      const size_t end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 1;
      out += ' ';
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

bool usesStandardModel(const std::string& shaderPath, const IncludeResolver& resolver) {
  static const std::regex include(R"re(#\s*include\s*"([^"]+)")re");
  static const std::regex brdfCall(R"(\bUNITY_BRDF_PBS\s*\()");
  bool includesPbs = false, callsBrdf = false;
  std::vector<std::string> pending = {shaderPath};
  std::set<std::string> seen;
  while (!pending.empty()) {
    const std::string file = pending.back();
    pending.pop_back();
    if (!seen.insert(file).second) continue;
    DiagnosticList ignored;
    const auto text = readSourceFile(file, ignored);
    if (!text) continue;
    const std::string code = withoutComments(*text);
    callsBrdf = callsBrdf || std::regex_search(code, brdfCall);
    for (std::sregex_iterator it(code.begin(), code.end(), include), end; it != end; ++it) {
      const std::string name = (*it)[1].str();
      if (fs::path(name).filename() == "UnityPBSLighting.cginc") includesPbs = true;
      const auto resolved = resolver.resolve(name, file);
      if (resolved && !insideFolder(*resolved, resolver.shaderlibDir)) pending.push_back(*resolved);
    }
  }
  return includesPbs && callsBrdf;
}

}  // namespace prism::validation
