#pragma once
// Compiling only what scenes need: a pass keeps the variants a collection
// names for its shader, and nothing else. An entry marked allVariants keeps
// every multi_compile combination, with shader_feature sets only as the
// collection's materials set them (Unity's rule for shader_feature).

#include <cstddef>
#include <string>
#include <vector>

#include "prism/compiler/shader_variants.h"
#include "prism/compiler/variant_collection.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism {

struct StrippingStats {
  size_t kept = 0, stripped = 0;
};

// Filters `passes` in place (order kept) and sets each pass's
// strippedVariants. Variants the collection names that the shader does not
// make are warnings: the collection is out of date.
StrippingStats stripVariants(std::vector<PassVariants>& passes, const std::string& shaderName,
                             const std::string& shaderPath, const VariantCollection& keep, DiagnosticList& diagnostics);

}  // namespace prism
