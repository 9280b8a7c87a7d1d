#include "prism/variants/expansion.h"

#include <limits>
#include <unordered_set>

namespace prism::variants {
namespace {

uint64_t saturatingMultiply(uint64_t a, uint64_t b) {
  if (a != 0 && b > std::numeric_limits<uint64_t>::max() / a) return std::numeric_limits<uint64_t>::max();
  return a * b;
}

std::string describeDeclaration(const KeywordDeclaration& declaration) {
  std::string text = declaration.pragma;
  for (const std::string& option : declaration.options) text += ' ' + (option.empty() ? "_" : option);
  return text;
}

// The keyword id of each choice of each declaration (nullopt: no keyword).
using ChoiceIds = std::vector<std::vector<std::optional<KeywordId>>>;

bool internKeywords(VariantSet& set, ChoiceIds& choices, DiagnosticList& diagnostics) {
  for (const KeywordDeclaration& declaration : set.declarations) {
    std::vector<std::optional<KeywordId>>& ids = choices.emplace_back();
    for (const std::string& option : declaration.options) {
      if (option.empty()) {
        ids.push_back(std::nullopt);
        continue;
      }
      std::optional<KeywordId> id = set.space.add(option, declaration.stages);
      if (!id) {
        diagnostics.error(declaration.location, "pass declares more than " +
                                                    std::to_string(kMaxKeywordsPerPass) + " keywords");
        return false;
      }
      ids.push_back(id);
    }
  }
  return true;
}

void reportExplosion(const VariantSet& set, const ExpansionOptions& options, const SourceLocation& at,
                     DiagnosticList& diagnostics) {
  std::string product;
  for (const KeywordDeclaration& declaration : set.declarations) {
    if (!product.empty()) product += " x ";
    product += std::to_string(declaration.options.size());
  }
  const std::string total = set.product == std::numeric_limits<uint64_t>::max()
                                ? "more than 18446744073709551615"
                                : std::to_string(set.product);
  diagnostics.error(at, "pass has " + total + " variants (" + product + "), above the limit of " +
                            std::to_string(options.maxVariants) + " (raise it with --max-variants)");
  for (const KeywordDeclaration& declaration : set.declarations)
    diagnostics.note(declaration.location, "'" + describeDeclaration(declaration) + "' gives " +
                                               std::to_string(declaration.options.size()) + " choices");
}

VariantKey skipMask(const VariantSet& set, const KeywordPragmas& pragmas, DiagnosticList& diagnostics) {
  VariantKey mask;
  for (const PragmaArgument& keyword : pragmas.skippedKeywords) {
    if (std::optional<KeywordId> id = set.space.find(keyword.text))
      mask.enable(*id);
    else
      diagnostics.warning(keyword.location,
                          "skip_variants names '" + keyword.text + "', which no keyword pragma of the pass declares");
  }
  return mask;
}

// A requirement by keyword ids; a keyword the pass does not declare (an
// option removed it) is no requirement, and a missing alternative never helps.
struct Requirement {
  KeywordId keyword;
  VariantKey anyOf;
};

std::vector<Requirement> requirementsOf(const VariantSet& set, const KeywordPragmas& pragmas) {
  std::vector<Requirement> out;
  for (const KeywordRequirement& r : pragmas.requirements) {
    const std::optional<KeywordId> keyword = set.space.find(r.keyword);
    if (!keyword) continue;
    Requirement requirement{*keyword, {}};
    for (const std::string& name : r.anyOf)
      if (const std::optional<KeywordId> id = set.space.find(name)) requirement.anyOf.enable(*id);
    out.push_back(requirement);
  }
  return out;
}

bool meetsRequirements(const VariantKey& key, const std::vector<Requirement>& requirements) {
  for (const Requirement& r : requirements)
    if (key.has(r.keyword) && !key.intersects(r.anyOf)) return false;
  return true;
}

// Whether one choice of every declaration makes exactly `key`.
bool madeByChoices(const VariantKey& key, const ChoiceIds& choices) {
  VariantKey made;
  for (const auto& ids : choices) {
    size_t enabled = 0;
    bool hasNone = false;
    for (const std::optional<KeywordId>& id : ids) {
      if (!id) hasNone = true;
      if (id && key.has(*id)) {
        ++enabled;
        made.enable(*id);
      }
    }
    if (enabled > 1 || (enabled == 0 && !hasNone)) return false;
  }
  return made == key;
}

// The wanted combinations the pass makes, in the order given, each once.
void buildWanted(VariantSet& set, const ChoiceIds& choices, const VariantKey& skip,
                 const std::vector<Requirement>& requirements, const std::vector<std::vector<std::string>>& wanted) {
  std::unordered_set<VariantKey, VariantKeyHash> seen;
  for (const std::vector<std::string>& names : wanted) {
    VariantKey key;
    bool known = true;
    for (const std::string& name : names) {
      const std::optional<KeywordId> id = set.space.find(name);
      known = known && id.has_value();
      if (id) key.enable(*id);
    }
    if (known && !key.intersects(skip) && meetsRequirements(key, requirements) && madeByChoices(key, choices) &&
        seen.insert(key).second)
      set.variants.push_back(key);
  }
  set.fromWantedList = true;
}

}  // namespace

VariantSet expandVariants(const KeywordPragmas& pragmas, const ExpansionOptions& options,
                          const SourceLocation& passLocation, DiagnosticList& diagnostics,
                          const std::vector<std::vector<std::string>>* wanted) {
  VariantSet set;
  set.declarations = pragmas.declarations;
  ChoiceIds choices;
  if (!internKeywords(set, choices, diagnostics)) {
    set.refused = true;
    return set;
  }
  for (const auto& ids : choices) set.product = saturatingMultiply(set.product, ids.size());
  if (set.product > options.maxVariants && wanted && wanted->size() <= options.maxVariants) {
    buildWanted(set, choices, skipMask(set, pragmas, diagnostics), requirementsOf(set, pragmas), *wanted);
    return set;
  }
  if (set.product > options.maxVariants) {
    const SourceLocation& at = set.declarations.empty() ? passLocation : set.declarations.front().location;
    reportExplosion(set, options, at, diagnostics);
    set.refused = true;
    return set;
  }

  const VariantKey skip = skipMask(set, pragmas, diagnostics);
  const std::vector<Requirement> requirements = requirementsOf(set, pragmas);
  std::unordered_set<VariantKey, VariantKeyHash> seen;
  // Odometer over the choices; the last declaration turns fastest.
  std::vector<size_t> digit(choices.size(), 0);
  for (uint64_t n = 0; n < set.product; ++n) {
    VariantKey key;
    for (size_t d = 0; d < choices.size(); ++d)
      if (const std::optional<KeywordId>& id = choices[d][digit[d]]) key.enable(*id);
    if (!meetsRequirements(key, requirements))
      ++set.leftOutByRequirements;
    else if (key.intersects(skip))
      ++set.skippedBySkipVariants;
    else if (!seen.insert(key).second)
      ++set.duplicatesRemoved;
    else
      set.variants.push_back(key);
    for (size_t d = choices.size(); d-- > 0;) {
      if (++digit[d] < choices[d].size()) break;
      digit[d] = 0;
    }
  }
  if (set.variants.empty()) {
    diagnostics.error(pragmas.skippedKeywords.front().location,
                      "skip_variants leaves the pass without variants (it removes all " +
                          std::to_string(set.skippedBySkipVariants) + "): nothing is left to draw with");
  }
  return set;
}

}  // namespace prism::variants
