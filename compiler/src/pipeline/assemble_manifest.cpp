#include "prism/compiler/pipeline/assemble_manifest.h"

namespace prism::pipeline {

Manifest assembleManifest(const ManifestInputs& inputs) {
  Manifest manifest;
  manifest.shader = inputs.ast.name;
  manifest.source = inputs.path;
  manifest.ast = &inputs.ast;
  const CompileOptions& options = inputs.options;
  manifest.options = {optimizationLevelName(options.optimize), options.stripDebugInfo,
                      colorSpaceName(options.colorSpace), options.halfPrecision};
  for (size_t p = 0; p < inputs.passes.size(); ++p) {
    const PassVariants& pass = inputs.passes[p];
    ManifestPass entry;
    entry.index = pass.index;
    entry.subShader = pass.subShader;
    entry.source = pass.pass;
    entry.strippedVariants = pass.strippedVariants;
    if (const std::optional<PassProgram>& program = inputs.programs[p]) {
      entry.vertexEntry = program->vertexEntry;
      entry.fragmentEntry = program->fragmentEntry;
      entry.target = program->target;
      entry.keywordSpace = &pass.variants;
      for (const LinkedVariant& v : inputs.linked[p].variants)
        entry.variants.push_back({v.keywords, v.vertexBlob, v.fragmentBlob});
      entry.descriptorLayouts = inputs.linked[p].descriptorLayouts;
    }
    manifest.passes.push_back(std::move(entry));
  }
  for (const auto& [hash, blob] : inputs.blobs)
    manifest.blobs[hash] = {hash, blob.spirv.size() * 4, blob.reflection};
  return manifest;
}

}  // namespace prism::pipeline
