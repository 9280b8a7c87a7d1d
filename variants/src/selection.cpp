#include "prism/variants/selection.h"

#include <algorithm>

namespace prism::variants {

std::string setChoice(const KeywordDeclaration& declaration, const std::vector<std::string>& enabledKeywords) {
  for (const std::string& option : declaration.options)
    if (!option.empty() && std::find(enabledKeywords.begin(), enabledKeywords.end(), option) != enabledKeywords.end())
      return option;
  for (const std::string& option : declaration.options)
    if (option.empty()) return option;
  return declaration.options.empty() ? std::string() : declaration.options.front();
}

std::vector<std::string> withShaderFeatureDefaults(const VariantSet& set, std::vector<std::string> enabledKeywords) {
  std::vector<std::string> defaults;
  for (const KeywordDeclaration& declaration : set.declarations) {
    if (declaration.kind != DeclarationKind::ShaderFeature) continue;
    const std::string choice = setChoice(declaration, enabledKeywords);
    if (!choice.empty() && std::find(enabledKeywords.begin(), enabledKeywords.end(), choice) == enabledKeywords.end())
      defaults.push_back(choice);
  }
  enabledKeywords.insert(enabledKeywords.end(), defaults.begin(), defaults.end());
  return enabledKeywords;
}

// Unity 5.4's _OFF keywords, and later versions' LIGHTPROBE_SH: an object
// without lightmaps is lit by the light probes' spherical harmonics.
const std::vector<std::string> kNoLightmapKeywords = {"LIGHTMAP_OFF", "DIRLIGHTMAP_OFF", "DYNAMICLIGHTMAP_OFF",
                                                      "LIGHTPROBE_SH"};

std::vector<std::string> withNoLightmapKeywords(const VariantSet& set, std::vector<std::string> enabledKeywords) {
  for (const std::string& keyword : kNoLightmapKeywords)
    if (set.space.find(keyword) &&
        std::find(enabledKeywords.begin(), enabledKeywords.end(), keyword) == enabledKeywords.end())
      enabledKeywords.push_back(keyword);
  return enabledKeywords;
}

std::optional<VariantSelection> selectVariant(const VariantSet& set,
                                              const std::vector<std::string>& enabledKeywords) {
  if (set.variants.empty()) return std::nullopt;
  VariantSelection selection;
  for (const std::string& keyword : enabledKeywords) {
    if (std::optional<KeywordId> id = set.space.find(keyword))
      selection.requested.enable(*id);
    else
      selection.unknownKeywords.push_back(keyword);
  }
  size_t bestShared = 0;
  size_t bestExtra = 0;
  for (size_t i = 0; i < set.variants.size(); ++i) {
    const VariantKey& candidate = set.variants[i];
    if (candidate == selection.requested) {
      selection.index = i;
      selection.exact = true;
      return selection;
    }
    const size_t shared = candidate.sharedCount(selection.requested);
    const size_t extra = candidate.keywordCount() - shared;
    if (i == 0 || shared > bestShared || (shared == bestShared && extra < bestExtra)) {
      selection.index = i;
      bestShared = shared;
      bestExtra = extra;
    }
  }
  return selection;
}

}  // namespace prism::variants
