#pragma once
// Step: pair each variant's vertex and fragment programs (by StageKey, not by
// job order), check that the vertex outputs feed the fragment inputs, drop the
// vertex outputs a variant's fragment stage does not read, and count the
// distinct descriptor layouts of each pass's variants.

#include <map>
#include <string>
#include <vector>

#include "prism/compiler/compile_options.h"
#include "prism/compiler/pipeline/compile_programs.h"
#include "prism/compiler/pipeline/dedupe_programs.h"
#include "prism/compiler/pipeline/parse_and_expand.h"
#include "prism/compiler/pipeline/stage_jobs.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::pipeline {

struct LinkedVariant {
  std::vector<std::string> keywords;
  std::string vertexBlob, fragmentBlob;  // hashes
};

struct LinkedPass {
  std::vector<LinkedVariant> variants;  // empty for a pass without a program
  size_t descriptorLayouts = 0;
};

// A vertex program rebuilt without the outputs its fragment stage does not
// read, and the compile cache key it is kept under (the program's key and the
// locations read), so that a build record can name it as it names programs.
struct TrimmedBlob {
  CompileCache::Entry entry;
  std::string cacheKey;
};

struct LinkedStages {
  std::vector<LinkedPass> passes;  // one per pass of the shader
  // By hash: a vertex program shared by variants whose fragment stages read
  // different inputs gives one blob per set of inputs.
  std::map<std::string, TrimmedBlob> trimmedVertexBlobs;
};

struct LinkInputs {
  const ExpandedShader& shader;
  const std::vector<StageJob>& jobs;
  const DedupedPrograms& deduped;
  const CompiledPrograms& compiled;  // every program compiled
};

LinkedStages linkStages(const LinkInputs& inputs, const CompileOptions& options,
                                   DiagnosticList& diagnostics);

// Every variant with its keywords and no blobs, for a build that stops after
// expansion (expandShaderFile).
std::vector<LinkedPass> unlinkedPasses(const ExpandedShader& shader);

}  // namespace prism::pipeline
