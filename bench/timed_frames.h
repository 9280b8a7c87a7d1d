#pragma once
// Frame time as the benchmarks measure it: the frame is planned and its
// resources made once, then drawn `frames` more times, each timed from
// recording to read-back (record, submit, wait for the GPU, read back).

#include <chrono>
#include <optional>
#include <vector>

#include "prism/runtime/renderer.h"

namespace prism::bench {

inline std::optional<runtime::RenderResult> renderTimed(runtime::Renderer& renderer, const scene::Scene& scene,
                                                        const runtime::RenderOptions& options, int frames,
                                                        std::vector<double>& seconds, DiagnosticList& diagnostics) {
  return renderer.render(scene, options, diagnostics, [&](runtime::FrameReplay& frame) {
    for (int i = 0; i < frames; ++i) {
      const auto start = std::chrono::steady_clock::now();
      frame.draw(frame.drawCount());
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  });
}

}  // namespace prism::bench
