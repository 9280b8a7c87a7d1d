#include "prism/compiler/source_files.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace prism {

std::vector<std::string> IncludeResolver::searchOrder(const std::string& includingFile) const {
  std::vector<std::string> order;
  const std::string own = fs::path(includingFile).parent_path().string();
  order.push_back(own.empty() ? "." : own);
  for (const std::string& dir : includeDirs) order.push_back(dir);
  if (!shaderlibDir.empty()) order.push_back(shaderlibDir);
  return order;
}

std::optional<std::string> IncludeResolver::resolve(const std::string& name, const std::string& includingFile) const {
  if (fs::path(name).is_absolute()) {
    if (fs::is_regular_file(name)) return fs::path(name).lexically_normal().string();
    return std::nullopt;
  }
  for (const std::string& dir : searchOrder(includingFile)) {
    const fs::path candidate = (fs::path(dir) / name).lexically_normal();
    std::error_code ignored;
    if (fs::is_regular_file(candidate, ignored)) return candidate.string();
  }
  return std::nullopt;
}

std::shared_ptr<const std::string> SourceFileCache::read(const std::string& path) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = files_.find(path); it != files_.end()) return it->second;
  }
  std::ifstream in(path, std::ios::binary);
  std::shared_ptr<const std::string> text;
  if (in) {
    std::ostringstream buffer;
    buffer << in.rdbuf();
    // Without a byte-order mark, which glslang's preprocessor would take for text.
    text = std::make_shared<const std::string>(withoutByteOrderMark(buffer.str()));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return files_.emplace(path, text).first->second;
}

std::set<std::string> SourceFileCache::filesRead() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<std::string> paths;
  for (const auto& [path, text] : files_)
    if (text) paths.insert(path);
  return paths;
}

}  // namespace prism
