#include "prism/manifest/reflection.h"

namespace prism {

const char* stageName(ShaderStage stage) { return stage == ShaderStage::Vertex ? "vertex" : "fragment"; }

}  // namespace prism
