#include "prism/io/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>

namespace prism {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTemporaryMarker = ".tmp-";

// "NAME.tmp-PID-N" → PID, or 0 when `file` is not a temporary file of `name`.
pid_t temporaryOwner(const std::string& file, const std::string& name) {
  const std::string prefix = name + kTemporaryMarker;
  if (file.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string rest = file.substr(prefix.size());
  const size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789-") != std::string::npos) return 0;
  return static_cast<pid_t>(std::stol(rest.substr(0, dash)));
}

bool processIsGone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

// A run killed between writing and renaming leaves NAME.tmp-PID-N behind; the
// first write into a folder removes those whose process has ended. Blob
// folders hold thousands of files: each folder is scanned once per process.
void removeStaleTemporariesOnce(const fs::path& target) {
  static std::mutex mutex;
  static std::set<std::string> scanned;
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!scanned.insert(folder.string()).second) return;
  }
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string file = it->path().filename().string();
    const size_t marker = file.rfind(kTemporaryMarker);
    if (marker == std::string::npos || marker == 0) continue;
    const pid_t owner = temporaryOwner(file, file.substr(0, marker));
    if (owner > 0 && owner != ::getpid() && processIsGone(owner)) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

std::string reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }

}  // namespace

bool writeFileAtomically(const std::string& path, std::string_view content, std::string& error) {
  // A device or pipe (/dev/null, /dev/stdout) cannot be replaced by a rename: write into it.
  std::error_code ignored;
  const fs::file_status status = fs::status(path, ignored);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    errno = 0;
    std::ofstream out(path, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();  // a full device (/dev/full) fails only when the buffer is flushed
    if (out) return true;
    error = "cannot write '" + path + "'" + reason();
    return false;
  }
  removeStaleTemporariesOnce(path);
  static std::atomic<unsigned> counter{0};
  const std::string temporary = path + kTemporaryMarker + std::to_string(getpid()) + "-" + std::to_string(counter++);
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = "cannot create '" + temporary + "'" + reason();
      return false;
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      error = "cannot write '" + temporary + "'" + reason();
      std::remove(temporary.c_str());
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    error = "cannot rename '" + temporary + "' to '" + path + "': " + std::strerror(errno);
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

}  // namespace prism
