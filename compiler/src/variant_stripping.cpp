#include "prism/compiler/variant_stripping.h"

#include <algorithm>

#include "prism/variants/selection.h"

namespace prism {
namespace {

using variants::KeywordDeclaration;
using variants::VariantKey;
using variants::VariantSet;

bool setsEqual(const VariantSet& set, const VariantKey& key, const std::vector<std::string>& keywords) {
  return sameKeywords(key.names(set.space), keywords);
}

// Whether the variant's shader_feature sets are as one of the materials sets them.
bool materialsMake(const VariantSet& set, const VariantKey& key, const std::vector<std::vector<std::string>>& materials) {
  const std::vector<std::vector<std::string>> none{{}};
  for (const std::vector<std::string>& material : materials.empty() ? none : materials) {
    bool all = true;
    for (const KeywordDeclaration& d : set.declarations) {
      if (d.kind != variants::DeclarationKind::ShaderFeature) continue;
      const std::string choice = variants::setChoice(d, material);
      for (const std::string& option : d.options) {
        if (option.empty()) continue;
        const bool enabled = key.has(*set.space.find(option));
        all = all && enabled == (option == choice);
      }
    }
    if (all) return true;
  }
  return false;
}

}  // namespace

StrippingStats stripVariants(std::vector<PassVariants>& passes, const std::string& shaderName,
                             const std::string& shaderPath, const VariantCollection& keep, DiagnosticList& diagnostics) {
  StrippingStats stats;
  const CollectedShader* entry = keep.find(shaderName);
  if (!entry)
    diagnostics.warning({shaderPath, 0, 0},
                        "shader '" + shaderName + "' is not in the variant collection: every variant is stripped");
  const CollectedShader empty;
  const CollectedShader& wanted = entry ? *entry : empty;

  for (const CollectedVariant& v : wanted.variants) {
    auto pass = std::find_if(passes.begin(), passes.end(), [&](const PassVariants& p) { return p.index == v.pass; });
    const bool exists = pass != passes.end() && pass->pass->program &&
                        std::any_of(pass->variants.variants.begin(), pass->variants.variants.end(),
                                    [&](const VariantKey& key) { return setsEqual(pass->variants, key, v.keywords); });
    if (!exists)
      diagnostics.warning({shaderPath, 0, 0}, "the variant collection names pass " + std::to_string(v.pass) + " variant " +
                                                  variants::describeKeywordNames(v.keywords) +
                                                  ", which this shader does not make: is the collection out of date?");
  }

  for (PassVariants& pass : passes) {
    if (!pass.pass->program) continue;
    std::vector<VariantKey>& list = pass.variants.variants;
    const size_t before = list.size();
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const VariantKey& key) {
                                if (wanted.allVariants && materialsMake(pass.variants, key, wanted.materialKeywords))
                                  return false;
                                return std::none_of(wanted.variants.begin(), wanted.variants.end(),
                                                    [&](const CollectedVariant& v) {
                                                      return v.pass == pass.index &&
                                                             setsEqual(pass.variants, key, v.keywords);
                                                    });
                              }),
               list.end());
    // A pass built from the wanted list never had the rest: count them from its product.
    const uint64_t made = pass.variants.fromWantedList ? pass.variants.product : before;
    pass.strippedVariants = made - list.size();
    stats.kept += list.size();
    stats.stripped += made - list.size();
  }
  return stats;
}

}  // namespace prism
