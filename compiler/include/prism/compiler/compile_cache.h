#pragma once
// A content-addressed on-disk cache of compiled stage programs. The key is a
// strong hash of everything that decides the output (tool and library
// versions, options, stage, entry point, preprocessed source), so a hit can
// be used as is. Entries carry a hash of their own bytes and are verified on
// every read: a corrupt entry is a miss, recompiled and rewritten.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "prism/compiler/reflection.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism {

class CompileCache {
 public:
  struct Entry {
    std::vector<uint32_t> spirv;
    StageReflection reflection;
    // The warnings (and their notes) compiling it gave: shown again on a hit,
    // or a warning would be seen once and then never again.
    std::vector<Diagnostic> warnings;
    // SHA-256 of the exact text compiled, line markers included. Keys leave
    // lines out (pipeline/dedupe_programs.h), so a hit may come from text whose
    // lines have since moved: an entry with warnings is used only for the same
    // text, or its warnings would point at the wrong lines.
    std::string sourceDigest;
  };

  explicit CompileCache(std::string directory) : directory_(std::move(directory)) {}

  // `corruptFound`, when given, is set when the entry failed its check.
  std::optional<Entry> load(const std::string& key, bool* corruptFound = nullptr);
  // Only the SPIR-V of the entry under `key`, checked as load checks the whole
  // entry, without reading its reflection (a build record names the blobs it
  // needs by their programs' keys). Nothing is counted or removed: whoever
  // finds nothing here loads the program and finds out why.
  std::optional<std::vector<uint32_t>> loadSpirv(const std::string& key) const;
  // Best effort: a cache that cannot be written only costs time.
  void store(const std::string& key, const Entry& entry);

  size_t corruptEntriesFound() const { return corrupt_; }
  const std::string& directory() const { return directory_; }

  // $XDG_CACHE_HOME/prism, else ~/.cache/prism.
  static std::string defaultDirectory();

 private:
  std::string pathOf(const std::string& key) const;
  std::string directory_;
  std::atomic<size_t> corrupt_{0};
};

}  // namespace prism
