#pragma once
// Step: identical SPIR-V is one blob, named by the SHA-256 of its bytes.

#include <map>
#include <string>

#include "prism/compiler/compile_cache.h"
#include "prism/compiler/pipeline/compile_programs.h"

namespace prism::pipeline {

// By hash; a blob's reflection is that of the first program that made it.
std::map<std::string, CompileCache::Entry> collectBlobs(const CompiledPrograms& compiled);

}  // namespace prism::pipeline
