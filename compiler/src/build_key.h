#pragma once
// What decides the outputs of a build besides the files it reads and the
// output folder, as hash fields: the key of build stamps (with the output
// folder added) and of build records (build_stamp.h, build_record.h), one
// function so the two can never disagree about what a build depends on.

#include <string>

#include "prism/compiler/compile_options.h"
#include "prism/manifest/content_hash.h"

namespace prism {

// Prism's version, glslang's, SPIRV-Tools' and SPIRV-Cross's, the format of
// what a build writes (kBuildOutputsFormat), the shader's path as given and
// every option that changes what is written.
void addBuildKeyFields(Sha256& hash, const std::string& shaderPath, const CompileOptions& options);

}  // namespace prism
