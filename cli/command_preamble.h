#pragma once
// What every `prism` subcommand reads the same way, in one place: -h/--help,
// -o/--output, --diagnostics-format=text|json, the count of positional
// arguments, and usage errors with one message shape and exit status 2.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "command_line.h"
#include "diagnostics_output.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::cli {

enum class OutputOption { None, Optional, Required };

constexpr size_t kAnyCount = static_cast<size_t>(-1);

struct CommandSpec {
  std::string name;   // "compile", as in "prism compile: ..."
  const char* usage;  // the --help text
  std::vector<OptionSpec> options;  // the command's own; the shared ones are added
  OutputOption output = OutputOption::None;
  std::string missingOutput;  // the usage error when a required -o is absent
  size_t minPositional = 0, maxPositional = kAnyCount;
  std::string badPositionalCount;  // the usage error when the count is out of range
};

struct CommandArguments {
  std::string command;
  ParsedArguments parsed;             // the command's own options and the positional arguments
  std::optional<std::string> output;  // -o / --output
  DiagnosticsFormat diagnosticsFormat = DiagnosticsFormat::Text;

  // "prism COMMAND: message" and where to find the usage, on stderr; returns 2.
  int usageError(const std::string& message) const;
  // The diagnostics on stderr in the chosen format.
  void report(const DiagnosticList& diagnostics) const;
};

struct CommandStart {
  std::optional<int> exitNow;  // set when --help was shown (0) or the usage is wrong (2)
  CommandArguments arguments;
};

CommandStart startCommand(const CommandSpec& spec, const std::vector<std::string>& args);

// `--max-variants N` (variants, compile, collect) into `maxVariants` when given;
// the usage error's exit status when N is not a positive whole number.
std::optional<int> readMaxVariants(const CommandArguments& command, uint64_t& maxVariants);

}  // namespace prism::cli
