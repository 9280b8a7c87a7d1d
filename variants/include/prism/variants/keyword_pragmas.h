#pragma once
// Turns the pragma lines of one program into its keyword declarations:
// multi_compile / shader_feature with their _local, _vertex and _fragment
// suffixes, shortcuts from the table, and skip_variants.

#include <cstddef>
#include <optional>
#include <vector>

#include "prism/diagnostics/diagnostic.h"
#include "prism/variants/keyword_declaration.h"
#include "prism/variants/pragma.h"
#include "prism/variants/shortcut_table.h"

namespace prism::variants {

// The longest keyword name: each becomes a `#define` and glslang's
// preprocessor takes names of at most 1024 characters.
constexpr size_t kMaxKeywordLength = 1024;

struct KeywordPragmas {
  std::vector<KeywordDeclaration> declarations;  // in declaration order
  std::vector<PragmaArgument> skippedKeywords;   // from skip_variants
  std::vector<KeywordRequirement> requirements;  // from shortcuts
};

// True for pragma names this module understands (keyword sets, shortcuts,
// skip_variants), so callers can tell them from other pragmas.
bool isKeywordPragma(const Pragma& pragma, const ShortcutTable& shortcuts);

// Reads every keyword pragma in `pragmas`, ignoring the others.
KeywordPragmas collectKeywordPragmas(const std::vector<Pragma>& pragmas,
                                     const ShortcutTable& shortcuts,
                                     DiagnosticList& diagnostics);

}  // namespace prism::variants
