#pragma once
// What makes two draws of one variant need different pipelines: the render
// state, the winding (a mirroring transform flips it) and the target the
// pipeline was made for (its format and size: viewport and scissor are baked
// in). A string today; the typed render state will make it a packed struct.

#include <cstdint>
#include <string>

#include "prism/runtime/frame_plan.h"

namespace prism::runtime {

struct TargetShape {
  int format = 0;  // vk::ColorFormat
  uint32_t width = 0, height = 0;
};

std::string pipelineKey(const PipelineState& state, bool mirrored, const TargetShape& target);

}  // namespace prism::runtime
