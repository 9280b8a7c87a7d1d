#include "prism/variants/variant_key.h"

namespace prism::variants {

std::optional<KeywordId> KeywordSpace::add(const std::string& name, StageMask stages) {
  if (auto existing = find(name)) {
    stages_[*existing] = stages_[*existing] | stages;
    return existing;
  }
  if (names_.size() >= kMaxKeywordsPerPass) return std::nullopt;
  names_.push_back(name);
  stages_.push_back(stages);
  return static_cast<KeywordId>(names_.size() - 1);
}

std::optional<KeywordId> KeywordSpace::find(std::string_view name) const {
  // Passes hold tens of keywords: a linear scan beats a map here.
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<KeywordId>(i);
  return std::nullopt;
}

std::vector<KeywordId> VariantKey::ids() const {
  std::vector<KeywordId> result;
  for (size_t i = 0; i < kMaxKeywordsPerPass; ++i)
    if (bits_.test(i)) result.push_back(static_cast<KeywordId>(i));
  return result;
}

std::vector<std::string> VariantKey::names(const KeywordSpace& space) const {
  std::vector<std::string> result;
  for (KeywordId id : ids()) result.push_back(space.name(id));
  return result;
}

VariantKey VariantKey::forStage(const KeywordSpace& space, StageMask stage) const {
  VariantKey filtered;
  for (KeywordId id : ids())
    if (stageSees(space.stages(id), stage)) filtered.enable(id);
  return filtered;
}

std::string describeVariant(const VariantKey& key, const KeywordSpace& space) {
  return describeKeywordNames(key.names(space));
}

std::string describeKeywordNames(const std::vector<std::string>& keywords) {
  if (keywords.empty()) return "<no keywords defined>";
  std::string text;
  for (const std::string& name : keywords) {
    if (!text.empty()) text += ' ';
    text += name;
  }
  return text;
}

}  // namespace prism::variants
