#pragma once
// What every `prism` subcommand reads the same way, in one place: -h/--help,
// -o/--output, --diagnostics-format=text|json, --color=auto|always|never, the
// count of positional arguments, and usage errors with one message shape and
// exit status 2; and for the commands that preprocess shaders, -I,
// --unity-version, --unity-profile, --tier, -D, -U, and glslc's -Werror, -w,
// -q and -v (PRISM_SHADER_SOURCE_USAGE); and for the commands that read
// scenes, --unity-shaders DIR (PRISM_UNITY_SHADERS_USAGE).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_line.h"
#include "diagnostics_output.h"
#include "prism/compiler/compile_options.h"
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
  // Reads shader sources: accepts -I, --unity-version, --unity-profile,
  // --tier, -D and -U (readShaderSourceOptions).
  bool shaderSources = false;
  // Reads scenes that may name Unity's built-in shaders: accepts --unity-shaders DIR (unityShadersFolder).
  bool unityShaders = false;
  // Why `-o -` is a usage error ("compile writes a folder ..."); empty where
  // -o - is standard output.
  std::string noStandardOutput = {};
  // Why an input file `-` is a usage error; empty where `-` is standard
  // input, which can be read once.
  std::string noStandardInput = {};
};

// The --help lines of the shader-source options, the same in every command
// (a literal, so that usage texts can be joined with it at compile time).
#define PRISM_SHADER_SOURCE_USAGE \
  "  -I DIR                       add an include folder (repeatable), searched after the including\n" \
  "                               file's folder and before the bundled shader library\n" \
  "  --unity-version VERSION      the Unity compiler profile: 5.4 (default) or 2022.3 (docs/UNITY.md)\n" \
  "  --unity-profile FILE         add or replace a Unity version from a profile file (repeatable)\n" \
  "  --tier 1|2|3                 the graphics tier, for its macros (default 3)\n" \
  "  -D NAME[=VALUE]              define a macro after the profile's (repeatable; VALUE defaults to 1)\n" \
  "  -U NAME                      remove a macro the profile or an earlier -D defines (repeatable)\n" \
  "  -Werror                      treat warnings as errors\n" \
  "  -w                           suppress warnings\n" \
  "  -q                           quiet: print only diagnostics (no summary, no progress)\n" \
  "  -v                           verbose: also the details (e.g. a pass's descriptor layout count)\n" \
  "  --color WHEN                 colour diagnostics: auto (default: on a terminal, unless NO_COLOR\n" \
  "                               is set), always or never\n"

// The --help lines of --unity-shaders, the same in render, collect and validate.
#define PRISM_UNITY_SHADERS_USAGE \
  "  --unity-shaders DIR          Unity's built-in shaders (DIR holds CGIncludes/, DefaultResources/,\n" \
  "                               DefaultResourcesExtra/): materials' \"unity:NAME\" shaders, Fallback and\n" \
  "                               UsePass are found there by name, \"unity:REL.shader\" names a file there,\n" \
  "                               and they compile with DIR/CGIncludes\n"

// Every --json output is one JSON object whose first member is
// "formatVersion" (docs/JSON.md documents each, field by field); the version
// changes when a field changes meaning or goes away.
constexpr int kJsonFormatVersion = 1;

// {"formatVersion": kJsonFormatVersion}, to add a command's fields to.
nlohmann::ordered_json jsonOutput();

struct CommandArguments {
  std::string command;
  ParsedArguments parsed;             // the command's own options and the positional arguments
  std::optional<std::string> output;  // -o / --output
  DiagnosticsFormat diagnosticsFormat = DiagnosticsFormat::Text;
  bool color = false;             // --color, resolved for stderr
  bool warningsAsErrors = false;  // -Werror
  bool noWarnings = false;        // -w
  bool quiet = false;             // -q
  bool verbose = false;           // -v

  // "prism COMMAND: message" and where to find the usage, on stderr; returns 2.
  int usageError(const std::string& message) const;
  // The diagnostics on stderr in the chosen format, after -w and -Werror.
  void report(const DiagnosticList& diagnostics) const;
  // Warnings about the build's surroundings (a remote cache that failed): -w
  // drops them, but -Werror leaves them warnings: they say nothing of a shader.
  void reportEnvironmentWarnings(const DiagnosticList& diagnostics) const;
  // Whether `diagnostics` fail the command: an error, or with -Werror a warning.
  bool failed(const DiagnosticList& diagnostics) const;
  // -w drops warnings (and their notes), -Werror makes them errors.
  DiagnosticList withWarningOptions(const DiagnosticList& diagnostics) const;
  // Whether the output is `-o -`: standard output.
  bool outputIsStdout() const { return output && *output == "-"; }
  // The usage error's exit status when `--OPTION -` was given to an option
  // that writes or reads a folder or a file with a name of its own: `why`.
  std::optional<int> refuseDash(const std::string& option, const std::string& why) const;
};

// The name diagnostics give an input: "<stdin>" for "-", else the path.
std::string inputName(const std::string& path);

// The whole input `path`, or standard input when `path` is "-" (read as
// bytes); nullopt with an error at the file (the system's reason, "is a
// directory", ...) when it cannot be read.
std::optional<std::string> readInput(const std::string& path, DiagnosticList& diagnostics);

// `content` to `path` (atomically), or to standard output when `path` is "-";
// false, with an error at `path`, when it cannot be written.
bool writeOutput(const std::string& path, const std::string& content, DiagnosticList& diagnostics);

struct CommandStart {
  std::optional<int> exitNow;  // set when --help was shown (0) or the usage is wrong (2)
  CommandArguments arguments;
};

CommandStart startCommand(const CommandSpec& spec, const std::vector<std::string>& args);

// `--max-variants N` (variants, compile, collect) into `maxVariants` when given;
// the usage error's exit status when N is not a positive whole number.
std::optional<int> readMaxVariants(const CommandArguments& command, uint64_t& maxVariants);

// --unity-shaders DIR when given (a command whose spec sets `unityShaders`).
std::optional<std::string> unityShadersFolder(const CommandArguments& command);

// Each `--collection FILE` given (render, validate): only the variants the
// collections name compile on the fly (CompileOptions::keepOnly).
void readCollectionOptions(const CommandArguments& command, CompileOptions& options, DiagnosticList& diagnostics);

// -I (then the bundled library), the Unity profile (--unity-profile FILE
// adds or replaces versions in `profiles`, --unity-version picks one), --tier
// and -D/-U in the order given, into `options`; `profiles` must outlive it.
// The exit status when something is wrong: 2 for usage (an unknown version
// lists the known ones; a bad -D names it), 1 for a profile file with errors.
std::optional<int> readShaderSourceOptions(const CommandArguments& command, UnityProfileTable& profiles,
                                           CompileOptions& options);

}  // namespace prism::cli
