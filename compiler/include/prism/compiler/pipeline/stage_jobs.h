#pragma once
// Step: plan one job per variant and stage of every pass with a program, each
// with the defines it is preprocessed with. Jobs are in pass, variant, stage
// order; everything after refers to them by index or by StageKey.

#include <cstddef>
#include <string>
#include <tuple>
#include <vector>

#include "prism/compiler/compile_options.h"
#include "prism/compiler/glslang_frontend.h"
#include "prism/compiler/pipeline/parse_and_expand.h"

namespace prism::pipeline {

// Which stage of which variant of which pass.
struct StageKey {
  size_t pass = 0;
  size_t variant = 0;
  ShaderStage stage = ShaderStage::Vertex;

  bool operator<(const StageKey& other) const {
    return std::tie(pass, variant, stage) < std::tie(other.pass, other.variant, other.stage);
  }
};

struct StageJob {
  StageKey key;
  std::string preamble;  // the predefined macros (unity_defines.h)
};

std::vector<StageJob> planStageJobs(const ExpandedShader& shader, const CompileOptions& options);

}  // namespace prism::pipeline
