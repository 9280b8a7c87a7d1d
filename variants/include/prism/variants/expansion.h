#pragma once
// Expansion: the product of a pass's keyword sets in declaration order, with
// identical keyword combinations kept once, the shortcuts' requirements and
// skip_variants applied.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "prism/diagnostics/diagnostic.h"
#include "prism/variants/keyword_pragmas.h"
#include "prism/variants/variant_key.h"

namespace prism::variants {

struct ExpansionOptions {
  // A pass whose product of set sizes exceeds this is refused, before any
  // variant is built.
  uint64_t maxVariants = 65536;
  // Building from a variant collection: the keyword combinations wanted in a
  // pass (by pass index; null: no list). A pass whose product is above
  // maxVariants is then not refused: only the listed combinations it makes
  // are built, and the guard counts those.
  std::function<const std::vector<std::vector<std::string>>*(size_t passIndex)> onlyFor;
};

struct VariantSet {
  KeywordSpace space;
  std::vector<KeywordDeclaration> declarations;
  // The variants, unique, in product order (the first set varies slowest).
  std::vector<VariantKey> variants;
  // Product of the set sizes before dedupe, requirements and skip_variants (saturates at
  // UINT64_MAX).
  uint64_t product = 1;
  uint64_t duplicatesRemoved = 0;
  uint64_t skippedBySkipVariants = 0;
  uint64_t leftOutByRequirements = 0;  // a shortcut's `X needs A B` (shortcut_table.h)
  bool refused = false;  // above ExpansionOptions::maxVariants
  // Built from a list of wanted combinations instead of the whole product
  // (too large to enumerate): `variants` holds only those.
  bool fromWantedList = false;
};

// `passLocation` anchors diagnostics that concern the pass as a whole;
// `wanted` is ExpansionOptions::onlyFor's list for this pass.
VariantSet expandVariants(const KeywordPragmas& pragmas, const ExpansionOptions& options,
                          const SourceLocation& passLocation, DiagnosticList& diagnostics,
                          const std::vector<std::vector<std::string>>* wanted = nullptr);

}  // namespace prism::variants
