#include "command_line.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <iostream>

namespace prism::cli {

bool ParsedArguments::has(const std::string& name) const {
  return std::any_of(options.begin(), options.end(), [&](const auto& o) { return o.first == name; });
}

std::optional<std::string> ParsedArguments::value(const std::string& name) const {
  std::optional<std::string> result;
  for (const auto& [n, v] : options)
    if (n == name) result = v;
  return result;
}

std::vector<std::string> ParsedArguments::values(const std::string& name) const {
  std::vector<std::string> result;
  for (const auto& [n, v] : options)
    if (n == name) result.push_back(v);
  return result;
}

std::optional<ParsedArguments> parseArguments(const std::vector<std::string>& args,
                                              const std::vector<OptionSpec>& specs, std::string& error) {
  ParsedArguments parsed;
  bool onlyPositional = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (onlyPositional || arg.size() < 2 || arg[0] != '-' || arg == "-") {
      parsed.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      onlyPositional = true;
      continue;
    }
    std::string name = arg.substr(arg[1] == '-' ? 2 : 1);
    std::optional<std::string> inlineValue;
    if (arg[1] != '-' && name.size() > 1) {
      // -O0, -j4, -Idir: a one-letter option with its value attached.
      auto letter = std::find_if(specs.begin(), specs.end(),
                                 [&](const OptionSpec& s) { return s.name == name.substr(0, 1) && s.takesValue; });
      if (letter != specs.end()) {
        inlineValue = name.substr(1);
        name = name.substr(0, 1);
      }
    } else if (const size_t eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    auto spec = std::find_if(specs.begin(), specs.end(), [&](const OptionSpec& s) { return s.name == name; });
    if (spec == specs.end()) {
      error = "unknown option '" + arg + "'";
      return std::nullopt;
    }
    // As the user would write it: -o, --output.
    const std::string shown = (name.size() == 1 ? "-" : "--") + name;
    if (!spec->repeatable && parsed.has(name)) {
      error = "option '" + shown + "' given twice";
      return std::nullopt;
    }
    if (!spec->takesValue) {
      if (inlineValue) {
        error = "option '" + shown + "' takes no value";
        return std::nullopt;
      }
      parsed.options.emplace_back(name, "");
      continue;
    }
    if (!inlineValue && spec->valueOptional) inlineValue = "";
    if (!inlineValue) {
      if (i + 1 >= args.size()) {
        error = "option '" + shown + "' needs a value";
        return std::nullopt;
      }
      inlineValue = args[++i];
    }
    parsed.options.emplace_back(name, *inlineValue);
  }
  return parsed;
}

int usageError(const std::string& command, const std::string& message) {
  std::cerr << "prism " << command << ": " << message << "\n(run 'prism " << command << " --help' for usage)\n";
  return 2;
}

std::optional<unsigned long long> parseCount(const std::string& text) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) return std::nullopt;
  return value;
}

}  // namespace prism::cli
