#include "prism/variants/keyword_pragmas.h"

#include <string_view>

namespace prism::variants {
namespace {

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

bool consumePrefix(std::string_view& text, std::string_view prefix) {
  if (!startsWith(text, prefix)) return false;
  text.remove_prefix(prefix.size());
  return true;
}

// `multi_compile[_local][_stage]` / `shader_feature[_local][_stage]`.
// Returns false when the name has that form's start but an unknown tail.
bool parseDirectiveName(std::string_view name, KeywordDeclaration& out) {
  if (consumePrefix(name, "multi_compile"))
    out.kind = DeclarationKind::MultiCompile;
  else if (consumePrefix(name, "shader_feature"))
    out.kind = DeclarationKind::ShaderFeature;
  else
    return false;
  out.scope = consumePrefix(name, "_local") ? KeywordScope::Local : KeywordScope::Global;
  out.stages = StageMask::All;
  if (name.empty()) return true;
  if (name == "_vertex") {
    out.stages = StageMask::Vertex;
    return true;
  }
  if (name == "_fragment") {
    out.stages = StageMask::Fragment;
    return true;
  }
  // Stages Prism does not compile: their keywords reach neither vertex nor
  // fragment code, but still multiply the variants, as in Unity.
  if (name == "_geometry" || name == "_hull" || name == "_domain" || name == "_raytracing") {
    out.stages = StageMask::None;
    return true;
  }
  return false;
}

// For `multi_compile_vertex_local` the fix is the order of the suffixes; for
// anything else, a shortcut table that defines it.
std::string unknownDirectiveMessage(const std::string& name) {
  const std::string base = startsWith(name, "multi_compile") ? "multi_compile" : "shader_feature";
  const std::string tail = name.substr(base.size());
  for (const char* stage : {"_vertex", "_fragment", "_geometry", "_hull", "_domain", "_raytracing"}) {
    if (tail == std::string(stage) + "_local") {
      return "unknown keyword pragma '" + name + "': write the scope before the stage, '" + base + "_local" +
             stage + "'";
    }
  }
  return "unknown keyword pragma '" + name + "' declares no keywords here (add it to a shortcut table with "
         "--shortcuts)";
}

void expandShortcut(const Shortcut& shortcut, const Pragma& pragma, KeywordPragmas& out,
                    DiagnosticList& diagnostics) {
  std::vector<std::string> removed;
  for (const PragmaArgument& argument : pragma.arguments) {
    auto option = shortcut.options.find(argument.text);
    if (option == shortcut.options.end()) {
      diagnostics.warning(argument.location,
                          "unknown option '" + argument.text + "' for '" + shortcut.name + "' is ignored");
      continue;
    }
    removed.push_back(option->second);
  }
  for (const std::vector<std::string>& set : shortcut.sets) {
    KeywordDeclaration declaration;
    declaration.pragma = shortcut.name;
    declaration.location = pragma.location;
    for (const std::string& choice : set) {
      bool isRemoved = false;
      for (const std::string& r : removed) isRemoved = isRemoved || r == choice;
      if (!isRemoved) declaration.options.push_back(choice);
    }
    // An option may remove the only keyword of a set: then nothing is left to choose.
    if (declaration.options.empty()) continue;
    if (declaration.options.size() == 1 && declaration.options[0].empty()) continue;
    out.declarations.push_back(std::move(declaration));
  }
  out.requirements.insert(out.requirements.end(), shortcut.requirements.begin(), shortcut.requirements.end());
}

void readKeywordSet(const Pragma& pragma, KeywordDeclaration declaration, KeywordPragmas& out,
                    DiagnosticList& diagnostics) {
  declaration.pragma = pragma.name;
  declaration.location = pragma.location;
  for (const PragmaArgument& argument : pragma.arguments) {
    if (isNoKeyword(argument.text)) {
      declaration.options.push_back("");
    } else if (isValidKeywordName(argument.text) && argument.text.size() > kMaxKeywordLength) {
      diagnostics.error(argument.location, "keyword '" + argument.text.substr(0, 32) + "…' is " +
                                               std::to_string(argument.text.size()) + " characters long; at most " +
                                               std::to_string(kMaxKeywordLength));
    } else if (isValidKeywordName(argument.text)) {
      declaration.options.push_back(argument.text);
    } else {
      diagnostics.error(argument.location, "invalid keyword name '" + argument.text +
                                               "': keywords are identifiers (letters, digits and underscores, "
                                               "not starting with a digit)");
    }
  }
  if (pragma.arguments.empty()) {
    diagnostics.error(pragma.location, "'#pragma " + pragma.name + "' declares no keywords");
    return;
  }
  if (declaration.options.empty()) return;  // every argument was invalid, already reported
  // A lone shader_feature keyword can be switched off: Unity adds the `_` choice.
  if (declaration.kind == DeclarationKind::ShaderFeature && declaration.options.size() == 1 &&
      !declaration.options[0].empty())
    declaration.options.insert(declaration.options.begin(), "");
  out.declarations.push_back(std::move(declaration));
}

}  // namespace

bool isKeywordPragma(const Pragma& pragma, const ShortcutTable& shortcuts) {
  return pragma.name == "skip_variants" || shortcuts.find(pragma.name) != nullptr ||
         startsWith(pragma.name, "multi_compile") || startsWith(pragma.name, "shader_feature");
}

KeywordPragmas collectKeywordPragmas(const std::vector<Pragma>& pragmas, const ShortcutTable& shortcuts,
                                     DiagnosticList& diagnostics) {
  KeywordPragmas out;
  for (const Pragma& pragma : pragmas) {
    if (pragma.name == "skip_variants") {
      for (const PragmaArgument& argument : pragma.arguments) out.skippedKeywords.push_back(argument);
      continue;
    }
    if (const Shortcut* shortcut = shortcuts.find(pragma.name)) {
      expandShortcut(*shortcut, pragma, out, diagnostics);
      continue;
    }
    KeywordDeclaration declaration;
    if (parseDirectiveName(pragma.name, declaration)) {
      readKeywordSet(pragma, std::move(declaration), out, diagnostics);
    } else if (startsWith(pragma.name, "multi_compile") || startsWith(pragma.name, "shader_feature")) {
      diagnostics.warning(pragma.location, unknownDirectiveMessage(pragma.name));
    }
  }
  return out;
}

}  // namespace prism::variants
