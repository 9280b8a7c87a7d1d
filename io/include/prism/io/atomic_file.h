#pragma once
// Writes a file so that readers see the old content or the new, never half:
// the bytes go to a temporary file beside it, which is then renamed.

#include <string>
#include <string_view>

namespace prism {

// False, with `error` set, when the file cannot be written.
bool writeFileAtomically(const std::string& path, std::string_view content, std::string& error);

}  // namespace prism
