#include "command_preamble.h"

#include "prism/compiler/variant_collection.h"

#include <unistd.h>

#include <algorithm>

#include <iostream>
#include <sstream>

#include "commands/commands.h"
#include "prism/io/atomic_file.h"
#include "prism/io/read_file.h"
#include "shaderlib_location.h"
#include "standard_output.h"

namespace prism::cli {

nlohmann::ordered_json jsonOutput() {
  nlohmann::ordered_json j;
  j["formatVersion"] = kJsonFormatVersion;
  return j;
}

std::string inputName(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::optional<std::string> readInput(const std::string& path, DiagnosticList& diagnostics) {
  if (path != "-") return readSourceFile(path, diagnostics);
  std::ostringstream text;
  text << std::cin.rdbuf();
  if (std::cin.bad()) {
    diagnostics.error({inputName(path), 0, 0}, "cannot read standard input");
    return std::nullopt;
  }
  return text.str();
}

bool writeOutput(const std::string& path, const std::string& content, DiagnosticList& diagnostics) {
  if (path != "-") return writeFileAtomically(path, content, {path, 0, 0}, diagnostics);
  std::cout.write(content.data(), static_cast<std::streamsize>(content.size()));
  const std::string reason = takeStandardOutputError();
  if (!reason.empty()) diagnostics.error({"<stdout>", 0, 0}, "cannot write to standard output: " + reason);
  return reason.empty();
}

int CommandArguments::usageError(const std::string& message) const { return cli::usageError(command, message); }

std::optional<int> CommandArguments::refuseDash(const std::string& option, const std::string& why) const {
  for (const std::string& value : parsed.values(option))
    if (value == "-") return usageError("--" + option + " - is not possible: " + why);
  return std::nullopt;
}

std::optional<int> readMaxVariants(const CommandArguments& command, uint64_t& maxVariants) {
  const std::optional<std::string> text = command.parsed.value("max-variants");
  if (!text) return std::nullopt;
  const std::optional<unsigned long long> n = parseCount(*text);
  if (!n || *n == 0) return command.usageError("--max-variants needs a positive whole number, got '" + *text + "'");
  maxVariants = *n;
  return std::nullopt;
}

std::optional<int> readShaderSourceOptions(const CommandArguments& command, UnityProfileTable& profiles,
                                           CompileOptions& options) {
  const ParsedArguments& parsed = command.parsed;
  options.includes.includeDirs = parsed.values("I");
  options.includes.shaderlibDir = bundledShaderlibDir();

  profiles = UnityProfileTable::builtin();
  DiagnosticList problems;
  for (const std::string& path : parsed.values("unity-profile"))
    if (const std::optional<std::string> text = readSourceFile(path, problems)) profiles.load(*text, path, problems);
  if (problems.hasErrors()) {
    command.report(problems);
    return kExitInputErrors;
  }
  const std::string version = parsed.value("unity-version").value_or(kDefaultUnityVersion);
  options.unityProfile = profiles.find(version);
  if (!options.unityProfile)
    return command.usageError("unknown Unity version '" + version + "'; known versions: " + profiles.versionList());

  if (auto text = parsed.value("tier")) {
    if (*text != "1" && *text != "2" && *text != "3") return command.usageError("--tier is 1, 2 or 3, got '" + *text + "'");
    options.tier = (*text)[0] - '0';
  }
  options.macroEdits.clear();
  for (const auto& [name, value] : parsed.options) {
    if (name != "D" && name != "U") continue;
    std::string error;
    std::optional<MacroEdit> edit = name == "D" ? parseDefineArgument(value, error) : parseUndefineArgument(value, error);
    if (!edit) return command.usageError(error);
    options.macroEdits.push_back(std::move(*edit));
  }
  return std::nullopt;
}

DiagnosticList CommandArguments::withWarningOptions(const DiagnosticList& diagnostics) const {
  if (!noWarnings && !warningsAsErrors) return diagnostics;
  DiagnosticList out;
  bool dropping = false;
  for (Diagnostic d : diagnostics) {
    if (d.severity != Severity::Note) dropping = noWarnings && d.severity == Severity::Warning;
    if (dropping) continue;
    if (warningsAsErrors && d.severity == Severity::Warning) d.severity = Severity::Error;
    out.add(std::move(d));
  }
  return out;
}

bool CommandArguments::failed(const DiagnosticList& diagnostics) const {
  return withWarningOptions(diagnostics).hasErrors();
}

void CommandArguments::report(const DiagnosticList& diagnostics) const {
  DiagnosticsStyle style;
  style.format = diagnosticsFormat;
  style.color = color;
  writeDiagnostics(std::cerr, withWarningOptions(diagnostics), style);
}

void CommandArguments::reportEnvironmentWarnings(const DiagnosticList& diagnostics) const {
  if (noWarnings) return;
  CommandArguments asWarnings = *this;
  asWarnings.warningsAsErrors = false;
  asWarnings.report(diagnostics);
}

CommandStart startCommand(const CommandSpec& spec, const std::vector<std::string>& args) {
  CommandStart start;
  CommandArguments& arguments = start.arguments;
  arguments.command = spec.name;
  std::vector<OptionSpec> options = spec.options;
  options.push_back({"diagnostics-format", true});
  options.push_back({"color", true});
  options.push_back({"help"});
  options.push_back({"h"});
  if (spec.shaderSources)
    for (const char* name : {"I", "D", "U", "unity-profile"}) options.push_back({name, true, true});
  if (spec.shaderSources)
    for (const char* name : {"unity-version", "tier"}) options.push_back({name, true});
  if (spec.shaderSources)
    for (const char* name : {"Werror", "w", "q", "v"}) options.push_back({name, false, true});
  if (spec.unityShaders) options.push_back({"unity-shaders", true});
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
  ColorChoice color = ColorChoice::Auto;
  if (auto text = parsed->value("color"); text && !parseColorChoice(*text, color)) {
    start.exitNow = arguments.usageError("--color is auto, always or never, got '" + *text + "'");
    return start;
  }
  arguments.color = colorFor(color, STDERR_FILENO);
  arguments.warningsAsErrors = parsed->has("Werror");
  arguments.noWarnings = parsed->has("w");
  arguments.quiet = parsed->has("q");
  arguments.verbose = parsed->has("v");
  if (arguments.quiet && arguments.verbose) {
    start.exitNow = arguments.usageError("-q and -v contradict");
    return start;
  }
  const size_t positional = parsed->positional.size();
  if (positional < spec.minPositional || positional > spec.maxPositional) {
    start.exitNow = arguments.usageError(spec.badPositionalCount);
    return start;
  }
  // `-` is standard input or output wherever one file is read or written, and a usage error elsewhere.
  const size_t dashes = static_cast<size_t>(std::count(parsed->positional.begin(), parsed->positional.end(), "-"));
  if (dashes && !spec.noStandardInput.empty()) {
    start.exitNow = arguments.usageError("- (standard input) is not possible: " + spec.noStandardInput);
    return start;
  }
  if (dashes > 1) {
    start.exitNow = arguments.usageError("standard input (-) can be read once");
    return start;
  }
  arguments.output = parsed->value("o") ? parsed->value("o") : parsed->value("output");
  if (spec.output == OutputOption::Required && !arguments.output) {
    start.exitNow = arguments.usageError(spec.missingOutput);
    return start;
  }
  if (arguments.outputIsStdout() && !spec.noStandardOutput.empty()) {
    start.exitNow = arguments.usageError("-o - is not possible: " + spec.noStandardOutput);
    return start;
  }
  arguments.parsed = std::move(*parsed);
  return start;
}

std::optional<std::string> unityShadersFolder(const CommandArguments& command) {
  return command.parsed.value("unity-shaders");
}

void readCollectionOptions(const CommandArguments& command, CompileOptions& options, DiagnosticList& diagnostics) {
  for (const std::string& path : command.parsed.values("collection")) {
    auto collection = readCollection(path, diagnostics);
    if (!collection) continue;
    if (!options.keepOnly) options.keepOnly.emplace();
    options.keepOnly->merge(*collection);
  }
}

}  // namespace prism::cli
