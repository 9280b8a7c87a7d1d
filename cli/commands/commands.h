#pragma once
// The subcommands of `prism`. Each takes its arguments (after the subcommand
// name) and returns the process exit code: 0 success, 1 errors in the input,
// 2 bad usage.

#include <string>
#include <vector>

namespace prism::cli {

enum ExitCode { kExitSuccess = 0, kExitInputErrors = 1, kExitUsage = 2 };

int runVariantsCommand(const std::vector<std::string>& args);
int runCompileCommand(const std::vector<std::string>& args);
int runReflectCommand(const std::vector<std::string>& args);
int runRenderCommand(const std::vector<std::string>& args);
int runEmbedCommand(const std::vector<std::string>& args);
int runCollectCommand(const std::vector<std::string>& args);
int runValidateCommand(const std::vector<std::string>& args);

}  // namespace prism::cli
