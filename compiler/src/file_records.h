#pragma once
// Files as build stamps and build records keep them: each with its SHA-256,
// size and modification time, so that a later check hashes only a file whose
// size or time changed.

#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace prism {

// The SHA-256 of the file's bytes, or "missing" when it cannot be read.
std::string fileSha(const std::string& path);

// {"sha256", "size", "modified"} of a file whose bytes have `sha`. A file
// modified in the last two seconds keeps no time (an edit within the file
// system's time granularity could keep it), so it is hashed next time.
nlohmann::ordered_json fileRecord(const std::string& path, const std::string& sha);

// {"PATH": fileRecord, ...} for every file, each hashed once now.
nlohmann::ordered_json fileRecords(const std::set<std::string>& paths);

// Every entry of `files` (path -> record) names a file under `base` that still
// has its recorded content: the same size and time, else the same hash. The
// names go to `names` when it is given.
bool allCurrent(const nlohmann::json& files, const std::string& base, std::set<std::string>* names);

}  // namespace prism
