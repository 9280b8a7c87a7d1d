#pragma once
// The subcommands of `prism`. Each takes its arguments (after the subcommand
// name) and returns the process exit code: 0 success, 1 errors in the input,
// 2 bad usage.

#include <cstddef>
#include <string>
#include <vector>

namespace prism::cli {

enum ExitCode { kExitSuccess = 0, kExitInputErrors = 1, kExitUsage = 2 };

int runVariantsCommand(const std::vector<std::string>& args);
int runCompileCommand(const std::vector<std::string>& args);
int runGenerateCommand(const std::vector<std::string>& args);
int runReflectCommand(const std::vector<std::string>& args);
int runRenderCommand(const std::vector<std::string>& args);
int runEmbedCommand(const std::vector<std::string>& args);
int runCollectCommand(const std::vector<std::string>& args);
int runValidateCommand(const std::vector<std::string>& args);

struct Subcommand {
  const char* name;
  const char* summary;  // one line, for `prism --help`
  int (*run)(const std::vector<std::string>& args);
};

// Every subcommand, in the order `prism --help` lists them.
const std::vector<Subcommand>& subcommands();

// A count and its noun for a summary line: "1 variant", "2 variants".
inline std::string counted(size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

}  // namespace prism::cli
