#pragma once
// Where `#include` files come from and their text, read once per run and
// shared by every compile thread.

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/diagnostics/diagnostic.h"
#include "prism/io/read_file.h"

namespace prism {

// `#include "name"` resolves relative to the including file's folder, then
// in each -I folder in order, then in the bundled shader library (a program
// names its place: an installed package gives Prism_SHADERLIB_DIR).
struct IncludeResolver {
  std::vector<std::string> includeDirs;
  std::string shaderlibDir;

  std::optional<std::string> resolve(const std::string& name, const std::string& includingFile) const;
  // The folders tried for `includingFile`, in order, for "not found" messages.
  std::vector<std::string> searchOrder(const std::string& includingFile) const;
};

class SourceFileCache {
 public:
  // The file's text, or null when it cannot be read (readSourceFile's rules:
  // regular files only, with the system's reason).
  std::shared_ptr<const std::string> read(const std::string& path);
  // Why read(path) gave null: "cannot open file: No such file or directory",
  // "is a directory", ...; empty when it did not.
  std::string whyUnreadable(const std::string& path) const;
  // Every file read so far, for dependency files.
  std::set<std::string> filesRead() const;
  // The same files as build stamps and records keep them: {"PATH": {"sha256",
  // "size", "modified"}, ...} with the SHA-256 of the bytes read and the size
  // and time taken just before reading them, so that a stamp vouches for the
  // text this build used even if the file changes while it runs.
  nlohmann::ordered_json readRecords() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const std::string>> files_;
  std::map<std::string, nlohmann::ordered_json> records_;
  std::map<std::string, std::string> problems_;
};

}  // namespace prism
