#pragma once
// A frame's statistics and per-draw descriptions, from its plan: what was
// drawn, with which variants, and how batching and lights came out.

#include "prism/runtime/frame_plan.h"
#include "prism/runtime/renderer.h"
#include "prism/scene/scene.h"

namespace prism::runtime {

// Fills everything in `stats` but the device and pipelinesBound, and `draws`.
void describeFrame(const scene::Scene& scene, const FramePlan& plan, FrameStats& stats, std::vector<DrawInfo>& draws);

}  // namespace prism::runtime
