#pragma once
// Runs the real `prism` executable for end-to-end tests.

#include <string>
#include <vector>

namespace prism::test {

struct CommandResult {
  std::string out;
  std::string err;
  int exitCode = -1;
};

// Runs `prism ARGS...` in the source tree, so paths in its output are relative.
CommandResult runPrism(const std::vector<std::string>& args);
// The same with stderr on a pseudo-terminal (isatty is true there), for progress lines.
CommandResult runPrismWithTerminalStderr(const std::vector<std::string>& args);

std::string readFileOrEmpty(const std::string& path);
void writeFile(const std::string& path, const std::string& text);

// PRISM_BLESS=1 rewrites golden files instead of comparing with them.
bool blessing();

const char* sourceDir();

}  // namespace prism::test
