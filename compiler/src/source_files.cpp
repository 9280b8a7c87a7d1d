#include "prism/compiler/source_files.h"
#include "prism/io/source_text.h"
#include "prism/manifest/content_hash.h"
#include "file_records.h"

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
  // What exists is found, a folder or a device too: reading it then says what
  // it is, where "cannot find include" would mislead.
  std::error_code ignored;
  if (fs::path(name).is_absolute()) {
    if (fs::exists(name, ignored)) return fs::path(name).lexically_normal().string();
    return std::nullopt;
  }
  for (const std::string& dir : searchOrder(includingFile)) {
    const fs::path candidate = (fs::path(dir) / name).lexically_normal();
    if (fs::exists(candidate, ignored)) return candidate.string();
  }
  return std::nullopt;
}

std::shared_ptr<const std::string> SourceFileCache::read(const std::string& path) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = files_.find(path); it != files_.end()) return it->second;
  }
  DiagnosticList problems;
  std::shared_ptr<const std::string> text;
  nlohmann::ordered_json record;
  const std::optional<FileTimes> times = fileTimes(path);  // before reading: an edit meanwhile is a later time
  // Without a byte-order mark, which glslang's preprocessor would take for text, and with lone CRs as LFs.
  if (std::optional<std::string> content = readSourceFile(path, problems)) {
    record = fileRecord(sha256Hex(*content), times);
    text = std::make_shared<const std::string>(
        withLoneCarriageReturnsAsLineFeeds(std::string(withoutByteOrderMark(*content))));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!text && !problems.empty()) problems_.emplace(path, problems.items().front().message);
  const auto [it, added] = files_.emplace(path, text);
  if (added && text) records_.emplace(path, std::move(record));
  return it->second;
}

std::string SourceFileCache::whyUnreadable(const std::string& path) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = problems_.find(path);
  return it == problems_.end() ? std::string() : it->second;
}

nlohmann::ordered_json SourceFileCache::readRecords() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::ordered_json records = nlohmann::ordered_json::object();
  for (const auto& [path, record] : records_) records[path] = record;
  return records;
}

std::set<std::string> SourceFileCache::filesRead() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::set<std::string> paths;
  for (const auto& [path, text] : files_)
    if (text) paths.insert(path);
  return paths;
}

}  // namespace prism
