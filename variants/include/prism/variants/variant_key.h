#pragma once
// The keywords of one pass, interned, and a variant key: the set of keywords
// one variant enables, as a small fixed-size value.

#include <bitset>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "prism/variants/keyword_declaration.h"

namespace prism::variants {

// Unity allows 256 keywords in one shader; a pass needing more is refused.
constexpr size_t kMaxKeywordsPerPass = 256;

using KeywordId = uint16_t;

// The keywords one pass declares, numbered in order of first declaration.
class KeywordSpace {
 public:
  // Returns the id of `name`, adding it when new; `stages` widens the stages
  // that see it. Returns nullopt when the space is full.
  std::optional<KeywordId> add(const std::string& name, StageMask stages);

  std::optional<KeywordId> find(std::string_view name) const;
  const std::string& name(KeywordId id) const { return names_[id]; }
  StageMask stages(KeywordId id) const { return stages_[id]; }
  size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::vector<StageMask> stages_;
};

class VariantKey {
 public:
  VariantKey() = default;

  bool has(KeywordId id) const { return bits_.test(id); }
  void enable(KeywordId id) { bits_.set(id); }
  size_t keywordCount() const { return bits_.count(); }
  bool empty() const { return bits_.none(); }
  bool intersects(const VariantKey& other) const { return (bits_ & other.bits_).any(); }
  size_t sharedCount(const VariantKey& other) const { return (bits_ & other.bits_).count(); }

  // The ids of the enabled keywords, in declaration order.
  std::vector<KeywordId> ids() const;
  // Their names, in declaration order.
  std::vector<std::string> names(const KeywordSpace& space) const;
  // Only the keywords that `stage` sees: what that stage's compile defines.
  VariantKey forStage(const KeywordSpace& space, StageMask stage) const;

  bool operator==(const VariantKey& other) const { return bits_ == other.bits_; }
  bool operator!=(const VariantKey& other) const { return bits_ != other.bits_; }
  size_t hash() const { return std::hash<std::bitset<kMaxKeywordsPerPass>>{}(bits_); }

 private:
  std::bitset<kMaxKeywordsPerPass> bits_;
};

struct VariantKeyHash {
  size_t operator()(const VariantKey& key) const { return key.hash(); }
};

// Keywords joined by spaces, or "<no keywords defined>" as Unity prints it.
std::string describeVariant(const VariantKey& key, const KeywordSpace& space);
std::string describeKeywordNames(const std::vector<std::string>& keywords);

}  // namespace prism::variants
