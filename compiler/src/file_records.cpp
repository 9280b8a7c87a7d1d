#include "file_records.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "prism/io/read_file.h"
#include "prism/manifest/content_hash.h"

namespace fs = std::filesystem;

namespace prism {
namespace {

bool isCurrent(const nlohmann::json& record, const std::string& path) {
  if (!record.is_object() || !record.contains("sha256") || !record["sha256"].is_string()) return false;
  const std::optional<FileTimes> times = fileTimes(path);
  if (!times) return false;
  if (record.contains("size") && record["size"].is_number_unsigned() && record["size"].get<uintmax_t>() != times->size)
    return false;
  if (record.contains("size") && record.contains("modified") && record["modified"].is_number_integer() &&
      record["modified"].get<int64_t>() == times->modified)
    return true;
  return fileSha(path) == record["sha256"].get_ref<const std::string&>();
}

}  // namespace

std::optional<FileTimes> fileTimes(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::is_regular_file(status)) return std::nullopt;
  const uintmax_t size = fs::file_size(path, error);
  const fs::file_time_type time = fs::last_write_time(path, error);
  if (error) return std::nullopt;
  return FileTimes{size, std::chrono::duration_cast<std::chrono::nanoseconds>(time.time_since_epoch()).count()};
}

std::string fileSha(const std::string& path) {
  DiagnosticList unreadable;  // a file that cannot be read is simply not current
  const std::optional<std::string> bytes = readSourceFile(path, unreadable);
  return bytes ? sha256Hex(*bytes) : "missing";
}

nlohmann::ordered_json fileRecord(const std::string& path, const std::string& sha) {
  return fileRecord(sha, fileTimes(path));
}

nlohmann::ordered_json fileRecord(const std::string& sha, const std::optional<FileTimes>& times) {
  nlohmann::ordered_json record{{"sha256", sha}};
  if (!times) return record;
  record["size"] = times->size;
  const int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          fs::file_time_type::clock::now().time_since_epoch()).count();
  if (now - times->modified > int64_t{2'000'000'000}) record["modified"] = times->modified;
  return record;
}

nlohmann::ordered_json fileRecords(const std::set<std::string>& paths) {
  nlohmann::ordered_json records = nlohmann::ordered_json::object();
  for (const std::string& path : paths) {
    const std::optional<FileTimes> times = fileTimes(path);  // before reading: an edit meanwhile is a later time
    records[path] = fileRecord(fileSha(path), times);
  }
  return records;
}

bool allCurrent(const nlohmann::json& files, const std::string& base, std::set<std::string>* names) {
  if (!files.is_object()) return false;
  for (const auto& [file, record] : files.items()) {
    if (!isCurrent(record, (fs::path(base) / file).string())) return false;
    if (names) names->insert(file);
  }
  return true;
}

}  // namespace prism
