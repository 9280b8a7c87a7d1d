#pragma once
// Shortcut pragmas such as `multi_compile_fwdadd` stand for a list of keyword
// sets. The table is data (variants/shortcuts.table, embedded in the build) so
// users can read it and extend it with files of the same format:
//
//   # comment
//   name: SET | SET | ... [; option=KEYWORD ...] [; KEYWORD needs KEYWORD... ]...
//
// where SET is a space-separated list of choices (`_` for no keyword), an
// option, given after the shortcut in a pragma, removes KEYWORD from its set
// (e.g. `#pragma multi_compile_fwdbase novertexlight`), and `X needs A B`
// leaves out every combination with X but neither A nor B (Unity compiles a
// shadow keyword only with the light types its include files support).

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "prism/diagnostics/diagnostic.h"

namespace prism::variants {

// A combination with `keyword` is made only when it has one of `anyOf`.
struct KeywordRequirement {
  std::string keyword;
  std::vector<std::string> anyOf;
};

struct Shortcut {
  std::string name;
  std::vector<std::vector<std::string>> sets;  // "" = no keyword
  std::map<std::string, std::string> options;  // option word -> keyword it removes
  std::vector<KeywordRequirement> requirements;
  SourceLocation location;                     // where the table defines it
};

class ShortcutTable {
 public:
  // The table shipped with Prism.
  static const ShortcutTable& builtin();

  // Adds (or replaces) the shortcuts defined in `text`; problems are reported
  // against `file`. Returns false when `text` had errors; good lines still load.
  bool load(std::string_view text, const std::string& file, DiagnosticList& diagnostics);

  const Shortcut* find(std::string_view name) const;
  const std::vector<Shortcut>& shortcuts() const { return shortcuts_; }

 private:
  std::vector<Shortcut> shortcuts_;
};

// The text of the built-in table (variants/shortcuts.table).
std::string_view builtinShortcutTableText();

}  // namespace prism::variants
