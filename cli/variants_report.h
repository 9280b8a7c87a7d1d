#pragma once
// The "show variants" report: the text form of Unity's compiled-variants
// overview, and its JSON form.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/compiler/shader_variants.h"
#include "prism/compiler/variant_collection.h"
#include "prism/compiler/shaderlab/ast.h"

namespace prism::cli {

struct ShaderReport {
  std::string file;
  std::unique_ptr<shaderlab::Shader> shader;  // null when the file did not parse
  std::vector<PassVariants> passes;          // point into *shader
  DiagnosticList diagnostics;
  // With `prism variants --scene`: what the scenes draw this shader with
  // (null when they do not use it).
  bool scenesGiven = false;
  const CollectedShader* sceneUse = nullptr;
};

// The format of Unity's "Compile and show code" variant overview, as quoted in
// Catlike Coding, "Rendering 5: Multiple Lights": "// Total snippets: N", then per program pass a
// separator, "// Snippet #i platforms ffffffff:" and its variants; with
// scenes, "N keyword variants used in scene:" and each one used instead of
// the variant count.
std::string formatVariantsText(const ShaderReport& report);

// {"shader", "file", "passes": [...], "diagnostics": [...]}; at most
// `variantListLimit` variants are listed per pass.
nlohmann::ordered_json variantsJson(const ShaderReport& report, size_t variantListLimit);

nlohmann::ordered_json diagnosticsJson(const DiagnosticList& diagnostics);

}  // namespace prism::cli
