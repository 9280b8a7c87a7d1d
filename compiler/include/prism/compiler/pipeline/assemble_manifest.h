#pragma once
// Step: the manifest of a build, from the expanded passes, their linked
// variants and the blobs. The only step that knows the manifest model.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_cache.h"
#include "prism/compiler/compile_options.h"
#include "prism/compiler/pipeline/link_stages.h"
#include "prism/compiler/pipeline/pass_program.h"
#include "prism/compiler/shader_variants.h"
#include "prism/compiler/shaderlab/ast.h"
#include "prism/manifest/manifest.h"

namespace prism::pipeline {

struct ManifestInputs {
  const std::string& path;  // the .shader file
  const CompileOptions& options;
  const shaderlab::Shader& ast;
  const std::vector<PassVariants>& passes;
  const std::vector<std::optional<PassProgram>>& programs;
  const std::vector<LinkedPass>& linked;  // one per pass
  const std::map<std::string, CompileCache::Entry>& blobs;
};

// A copy: the manifest holds values, nothing that points into the inputs.
manifest::Manifest assembleManifest(const ManifestInputs& inputs);

}  // namespace prism::pipeline
