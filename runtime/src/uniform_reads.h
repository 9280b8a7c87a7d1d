#pragma once
// Which uniforms a stage's SPIR-V reads, so that a warning names only what a
// shader uses: Unity's include files declare a hundred globals and every one
// is a member of the stage's uniform block whether the code reads it or not.
// Read: a member some access chain in a function selects (or every member of
// a block loaded whole), a texture or sampler some function loads. Names come
// from the reflection (the blob's own names are stripped).

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "prism/manifest/reflection.h"

namespace prism::runtime {

std::set<std::string> uniformsRead(const std::vector<uint32_t>& spirv, const StageReflection& reflection);

}  // namespace prism::runtime
