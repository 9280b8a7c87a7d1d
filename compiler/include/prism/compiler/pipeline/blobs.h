#pragma once
// Step: identical SPIR-V is one blob, named by the SHA-256 of its bytes.

#include <map>
#include <string>

#include "prism/compiler/compile_cache.h"
#include "prism/compiler/pipeline/compile_programs.h"
#include "prism/compiler/pipeline/link_stages.h"

namespace prism::pipeline {

// The blobs the linked variants use, by hash; a blob's reflection is that of
// the first program that made it.
std::map<std::string, CompileCache::Entry> collectBlobs(const CompiledPrograms& compiled, const LinkedStages& linked);

}  // namespace prism::pipeline
