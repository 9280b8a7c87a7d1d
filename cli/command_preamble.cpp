#include "command_preamble.h"

#include <iostream>

#include "commands/commands.h"

namespace prism::cli {

int CommandArguments::usageError(const std::string& message) const { return cli::usageError(command, message); }

std::optional<int> readMaxVariants(const CommandArguments& command, uint64_t& maxVariants) {
  const std::optional<std::string> text = command.parsed.value("max-variants");
  if (!text) return std::nullopt;
  const std::optional<unsigned long long> n = parseCount(*text);
  if (!n || *n == 0) return command.usageError("--max-variants needs a positive whole number, got '" + *text + "'");
  maxVariants = *n;
  return std::nullopt;
}

void CommandArguments::report(const DiagnosticList& diagnostics) const {
  writeDiagnostics(std::cerr, diagnostics, diagnosticsFormat);
}

CommandStart startCommand(const CommandSpec& spec, const std::vector<std::string>& args) {
  CommandStart start;
  CommandArguments& arguments = start.arguments;
  arguments.command = spec.name;
  std::vector<OptionSpec> options = spec.options;
  options.push_back({"diagnostics-format", true});
  options.push_back({"help"});
  options.push_back({"h"});
  if (spec.output != OutputOption::None) {
    options.push_back({"o", true});
    options.push_back({"output", true});
  }
  std::string error;
  auto parsed = parseArguments(args, options, error);
  if (!parsed) {
    start.exitNow = arguments.usageError(error);
    return start;
  }
  if (parsed->has("help") || parsed->has("h")) {
    std::cout << spec.usage;
    start.exitNow = kExitSuccess;
    return start;
  }
  if (parsed->has("o") && parsed->has("output")) {
    start.exitNow = arguments.usageError("option '--output' given twice");
    return start;
  }
  if (auto text = parsed->value("diagnostics-format"); text && !parseDiagnosticsFormat(*text, arguments.diagnosticsFormat)) {
    start.exitNow = arguments.usageError("--diagnostics-format is text or json, got '" + *text + "'");
    return start;
  }
  const size_t positional = parsed->positional.size();
  if (positional < spec.minPositional || positional > spec.maxPositional) {
    start.exitNow = arguments.usageError(spec.badPositionalCount);
    return start;
  }
  arguments.output = parsed->value("o") ? parsed->value("o") : parsed->value("output");
  if (spec.output == OutputOption::Required && !arguments.output) {
    start.exitNow = arguments.usageError(spec.missingOutput);
    return start;
  }
  arguments.parsed = std::move(*parsed);
  return start;
}

}  // namespace prism::cli
