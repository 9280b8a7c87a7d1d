#include "prism/compiler/compile_cache.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "prism/io/atomic_file.h"
#include "prism/io/read_file.h"
#include "prism/manifest/content_hash.h"
#include "prism/manifest/manifest_reader.h"
#include "prism/manifest/manifest_writer.h"
#include "prism/diagnostics/json_text.h"
#include "stored_warnings.h"

namespace fs = std::filesystem;

namespace prism {
namespace {

// Version 2 added the warnings, version 3 the entry's own key (an entry copied
// over another's file is then found out), the reflection of storage buffers and
// struct members and fragment outputs at their semantic's location, version 4
// the digest of the exact source text; an entry of another version is a miss.
const std::string kMagic = "PRISM-CACHE 4\n";
const std::string kMagicPrefix = "PRISM-CACHE ";

// Far above any stage program and its reflection.
constexpr std::uintmax_t kMaxEntryBytes = std::uintmax_t{256} << 20;

enum class EntryCheck { Valid, OtherVersion, Corrupt };

// magic, the entry's key and a newline, 64 hex digits of the payload's SHA-256, newline, payload;
// `payload` is set when the entry is valid.
EntryCheck checkEntry(const std::string& file, const std::string& key, std::string_view& payload) {
  if (file.compare(0, kMagicPrefix.size(), kMagicPrefix) == 0 && file.compare(0, kMagic.size(), kMagic) != 0)
    return EntryCheck::OtherVersion;
  const std::string keyLine = key + "\n";
  const size_t headerSize = kMagic.size() + keyLine.size() + 65;
  if (file.size() < headerSize + 8 || file.compare(0, kMagic.size(), kMagic) != 0) return EntryCheck::Corrupt;
  // A valid entry of another key (copied or renamed over this one) is not this entry.
  if (file.compare(kMagic.size(), keyLine.size(), keyLine) != 0) return EntryCheck::Corrupt;
  payload = std::string_view(file.data() + headerSize, file.size() - headerSize);
  if (file.compare(kMagic.size() + keyLine.size(), 64, sha256Hex(payload)) != 0) return EntryCheck::Corrupt;
  return EntryCheck::Valid;
}

// The SPIR-V at the payload's start, its size first; nullopt when the size does not fit.
std::optional<std::vector<uint32_t>> payloadSpirv(std::string_view payload) {
  uint64_t spirvBytes = 0;
  std::memcpy(&spirvBytes, payload.data(), 8);
  if (spirvBytes % 4 != 0 || spirvBytes > payload.size() - 8) return std::nullopt;
  std::vector<uint32_t> spirv(spirvBytes / 4);
  std::memcpy(spirv.data(), payload.data() + 8, spirvBytes);
  return spirv;
}

}  // namespace

std::string CompileCache::defaultDirectory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/prism";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/prism";
  return ".prism-cache";
}

std::string CompileCache::pathOf(const std::string& key) const {
  return directory_ + "/" + key.substr(0, 2) + "/" + key + ".entry";
}

std::optional<CompileCache::Entry> CompileCache::load(const std::string& key, bool* corruptFound) {
  std::error_code absent;
  if (!std::filesystem::exists(pathOf(key), absent)) return std::nullopt;
  // A folder, device, FIFO or oversized file where an entry should be is corrupt, never read.
  DiagnosticList unreadable;
  const std::optional<std::string> bytes = readSourceFile(pathOf(key), unreadable, kMaxEntryBytes);
  if (!bytes) {
    // Out of the way, so that storing the recompiled entry makes a real file.
    fs::remove(pathOf(key), absent);
    ++corrupt_;
    if (corruptFound) *corruptFound = true;
    return std::nullopt;
  }
  const std::string& file = *bytes;
  auto corrupt = [&]() -> std::optional<Entry> {
    ++corrupt_;
    if (corruptFound) *corruptFound = true;
    return std::nullopt;
  };
  std::string_view payload;
  const EntryCheck check = checkEntry(file, key, payload);
  if (check == EntryCheck::OtherVersion) return std::nullopt;  // compiled again and replaced
  if (check == EntryCheck::Corrupt) return corrupt();
  std::optional<std::vector<uint32_t>> spirv = payloadSpirv(payload);
  if (!spirv) return corrupt();
  Entry entry;
  entry.spirv = std::move(*spirv);
  const uint64_t spirvBytes = entry.spirv.size() * 4;
  // Then the reflection's size, the reflection, the source digest and the warnings.
  std::string_view rest = payload.substr(8 + spirvBytes);
  uint64_t reflectionBytes = 0;
  if (rest.size() < 8) return corrupt();
  std::memcpy(&reflectionBytes, rest.data(), 8);
  if (reflectionBytes > rest.size() - 8) return corrupt();
  DiagnosticList unread;  // a corrupt entry is counted and compiled again, not reported
  auto reflection = manifest::parseReflection(rest.substr(8, reflectionBytes), pathOf(key), unread);
  if (!reflection) return corrupt();
  entry.reflection = std::move(*reflection);
  // Then the source digest (64 hex digits) and the warnings.
  rest = rest.substr(8 + reflectionBytes);
  if (rest.size() < 64) return corrupt();
  entry.sourceDigest = std::string(rest.substr(0, 64));
  auto warnings = parseStoredWarnings(nlohmann::json::parse(rest.substr(64), nullptr, false));
  if (!warnings) return corrupt();
  entry.warnings = std::move(*warnings);
  return entry;
}

std::optional<std::vector<uint32_t>> CompileCache::loadSpirv(const std::string& key) const {
  std::error_code absent;
  if (!std::filesystem::exists(pathOf(key), absent)) return std::nullopt;
  DiagnosticList unreadable;
  const std::optional<std::string> bytes = readSourceFile(pathOf(key), unreadable, kMaxEntryBytes);
  std::string_view payload;
  if (!bytes || checkEntry(*bytes, key, payload) != EntryCheck::Valid) return std::nullopt;
  return payloadSpirv(payload);
}

void CompileCache::store(const std::string& key, const Entry& entry) {
  std::string payload(8, '\0');
  const uint64_t spirvBytes = entry.spirv.size() * 4;
  std::memcpy(payload.data(), &spirvBytes, 8);
  payload.append(reinterpret_cast<const char*>(entry.spirv.data()), spirvBytes);
  const std::string reflection = jsonText(manifest::reflectionJson(entry.reflection));
  const uint64_t reflectionBytes = reflection.size();
  payload.append(reinterpret_cast<const char*>(&reflectionBytes), 8);
  payload += reflection;
  payload += entry.sourceDigest.size() == 64 ? entry.sourceDigest : std::string(64, '0');
  payload += jsonText(storedWarningsJson(entry.warnings));
  const std::string path = pathOf(key);
  std::error_code ignored;
  fs::create_directories(fs::path(path).parent_path(), ignored);
  DiagnosticList unwritten;  // best effort: a miss next time
  writeFileAtomically(path, kMagic + key + "\n" + sha256Hex(payload) + "\n" + payload, {path, 0, 0}, unwritten);
}

}  // namespace prism

