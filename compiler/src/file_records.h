#pragma once
// Files as build stamps and build records keep them: each with its SHA-256,
// size and modification time, so that a later check hashes only a file whose
// size or time changed.

#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace prism {

// The SHA-256 of the file's bytes, or "missing" when it cannot be read.
std::string fileSha(const std::string& path);

// A file's size and modification time, in nanoseconds; nullopt when it is not a regular file.
struct FileTimes {
  uintmax_t size = 0;
  int64_t modified = 0;
};
std::optional<FileTimes> fileTimes(const std::string& path);

// {"sha256", "size", "modified"} of bytes with `sha` read just now from a file
// that had `timesBeforeRead` (taken first, so that an edit while reading shows
// as a later time). A file modified in the last two seconds keeps no time (an
// edit within the file system's time granularity could keep it), so it is
// hashed next time.
nlohmann::ordered_json fileRecord(const std::string& sha, const std::optional<FileTimes>& timesBeforeRead);
// The same for a file whose bytes are known to have `sha` now (an output just written).
nlohmann::ordered_json fileRecord(const std::string& path, const std::string& sha);

// {"PATH": fileRecord, ...} for every file, each hashed once now.
nlohmann::ordered_json fileRecords(const std::set<std::string>& paths);

// Every entry of `files` (path -> record) names a file under `base` that still
// has its recorded content: the same size and time, else the same hash. The
// names go to `names` when it is given.
bool allCurrent(const nlohmann::json& files, const std::string& base, std::set<std::string>* names);

}  // namespace prism
