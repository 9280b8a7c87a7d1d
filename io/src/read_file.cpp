#include "prism/io/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace prism {

std::optional<std::string> readSourceFile(const std::string& path, DiagnosticList& diagnostics,
                                          std::uintmax_t limit) {
  const SourceLocation at{path, 0, 0};
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    diagnostics.error(at, std::string("cannot open file: ") + std::strerror(errno));
    return std::nullopt;
  }
  struct stat status{};
  std::optional<std::string> text;
  if (::fstat(fd, &status) != 0) {
    diagnostics.error(at, std::string("cannot open file: ") + std::strerror(errno));
  } else if (S_ISDIR(status.st_mode)) {
    diagnostics.error(at, "is a directory");
  } else if (!S_ISREG(status.st_mode)) {
    diagnostics.error(at, "is not a regular file");
  } else if (static_cast<std::uintmax_t>(status.st_size) > limit) {
    diagnostics.error(at, "is larger than the limit of " + std::to_string(limit) + " bytes");
  } else {
    std::string bytes(static_cast<size_t>(status.st_size), '\0');
    size_t done = 0;
    bool failed = false;
    // Read to the size seen at open; a file that grows meanwhile is read as it was.
    while (done < bytes.size()) {
      const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        diagnostics.error(at, std::string("cannot read file: ") + std::strerror(errno));
        failed = true;
        break;
      }
      if (n == 0) break;
      done += static_cast<size_t>(n);
    }
    if (!failed) {
      bytes.resize(done);
      text = std::move(bytes);
    }
  }
  ::close(fd);
  return text;
}

std::string_view withoutByteOrderMark(std::string_view text) {
  constexpr std::string_view kMark = "\xEF\xBB\xBF";
  return text.substr(0, kMark.size()) == kMark ? text.substr(kMark.size()) : text;
}

}  // namespace prism
