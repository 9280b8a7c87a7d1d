#include "prism/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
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
  // strtoll, not stol: a name with more digits than a pid is not ours, not an exception.
  const long long pid = std::strtoll(rest.substr(0, dash).c_str(), nullptr, 10);
  return pid > 0 && pid <= std::numeric_limits<pid_t>::max() ? static_cast<pid_t>(pid) : 0;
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

// Writes into a device or pipe. O_NONBLOCK on open: a FIFO that nobody reads
// fails at once (ENXIO) instead of blocking forever; writing then blocks as usual.
bool writeIntoDevice(const std::string& path, std::string_view content) {
  errno = 0;
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  size_t done = 0;
  bool ok = true;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    done += static_cast<size_t>(n);
  }
  const int savedErrno = errno;
  if (::close(fd) != 0 && ok) return false;
  errno = savedErrno;
  return ok;
}

std::string reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }

}  // namespace

bool writeFileAtomically(const std::string& path, std::string_view content, const SourceLocation& at,
                         DiagnosticList& diagnostics) {
  // A device or pipe (/dev/null, /dev/stdout) cannot be replaced by a rename: write into it.
  std::error_code ignored;
  const fs::file_status status = fs::status(path, ignored);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    if (fs::is_directory(status)) {
      diagnostics.error(at, "cannot write '" + path + "': is a directory");
      return false;
    }
    if (!writeIntoDevice(path, content)) {
      diagnostics.error(at, "cannot write '" + path + "'" + reason());
      return false;
    }
    return true;
  }
  removeStaleTemporariesOnce(path);
  static std::atomic<unsigned> counter{0};
  const std::string temporary = path + kTemporaryMarker + std::to_string(getpid()) + "-" + std::to_string(counter++);
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      diagnostics.error(at, "cannot create '" + temporary + "'" + reason());
      return false;
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      diagnostics.error(at, "cannot write '" + temporary + "'" + reason());
      std::remove(temporary.c_str());
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    diagnostics.error(at, "cannot rename '" + temporary + "' to '" + path + "': " + std::strerror(errno));
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

bool writeFileAtomicallyIfChanged(const std::string& path, std::string_view content, const SourceLocation& at,
                                  DiagnosticList& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (in) {
    std::string existing((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.bad() && existing == content) return true;
  }
  return writeFileAtomically(path, content, at, diagnostics);
}

}  // namespace prism
