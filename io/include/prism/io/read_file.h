#pragma once
// Reading a whole input file, with the problem reported where the file is.
// Only regular files are read, and only up to a size limit: a scene that names
// /dev/zero, a FIFO or a folder is refused at once instead of blocking or
// filling memory.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "prism/diagnostics/diagnostic.h"

namespace prism {

// Larger inputs than any shader, scene, mesh, image or manifest Prism reads.
constexpr std::uintmax_t kDefaultReadLimit = std::uintmax_t{1} << 30;

// The whole file, or nullopt with an error at `path`: "cannot open file: "
// and the system's reason ("No such file or directory"), "is a directory", "is not a regular file", or
// "is larger than the limit of N bytes".
std::optional<std::string> readSourceFile(const std::string& path, DiagnosticList& diagnostics,
                                          std::uintmax_t limit = kDefaultReadLimit);

// `text` without the UTF-8 byte-order mark some editors put at the start of a
// file (Unity accepts it in .shader and include files). Columns of the first
// line then count from after the mark, as an editor shows them.
std::string_view withoutByteOrderMark(std::string_view text);

}  // namespace prism
