#pragma once
// Step: the manifest of a build, from the expanded passes, their linked
// variants and the blobs. The only step that knows the manifest model.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_cache.h"
#include "prism/compiler/compile_options.h"
#include "prism/compiler/manifest.h"
#include "prism/compiler/pipeline/link_stages.h"
#include "prism/compiler/pipeline/pass_program.h"
#include "prism/compiler/shader_variants.h"
#include "prism/compiler/shaderlab/ast.h"

namespace prism::pipeline {

struct ManifestInputs {
  const std::string& path;  // the .shader file
  const CompileOptions& options;
  const shaderlab::Shader& ast;             // the manifest points into it ...
  const std::vector<PassVariants>& passes;  // ... and into these: they must outlive it
  const std::vector<std::optional<PassProgram>>& programs;
  const std::vector<LinkedPass>& linked;  // one per pass
  const std::map<std::string, CompileCache::Entry>& blobs;
};

Manifest assembleManifest(const ManifestInputs& inputs);

}  // namespace prism::pipeline
