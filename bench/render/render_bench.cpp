// Frame time of every example scene at 512x512 on the Vulkan device (lavapipe
// by default), and what one more light costs as a pixel, a vertex or an SH
// light. Times are medians of repeated frames; costs are ratios against a
// baseline rendered in the same run, since these machines are noisy.
//
//   build/bin/prism_render_bench [examples/scenes] [frames]
//
// It links the runtime only, as a game does: the tutorial shader is compiled
// by the build (bench/CMakeLists.txt) for each colour space.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "prism/runtime/renderer.h"
#include "timed_frames.h"

namespace fs = std::filesystem;
using namespace prism;

namespace {

struct Timing {
  double median = 0;
  size_t draws = 0;
};

std::optional<Timing> timeScene(scene::Scene s, int frames) {
  s.width = s.height = 512;
  runtime::RendererOptions setup;
  setup.shaders.manifestDirectory =
      s.colorSpace == scene::ColorSpace::Linear ? PRISM_BENCH_LINEAR_MANIFESTS : PRISM_BENCH_GAMMA_MANIFESTS;
  runtime::Renderer renderer(setup);
  DiagnosticList diagnostics;
  std::vector<double> t;
  auto result = bench::renderTimed(renderer, s, {}, frames, t, diagnostics);
  if (!result) {
    for (const Diagnostic& d : diagnostics) std::fprintf(stderr, "%s\n", formatDiagnostic(d).c_str());
    return std::nullopt;
  }
  std::sort(t.begin(), t.end());
  return Timing{t[t.size() / 2], result->stats.drawCalls};
}

scene::Light pointLight(const char* name) {
  scene::Light l;
  l.name = name;
  l.type = scene::LightType::Point;
  l.position = {0.5, 1.5, 0.8};
  l.range = 10;
  l.color = {1, 0.8, 0.6};
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "examples/scenes";
  const int frames = argc > 2 ? std::max(3, std::atoi(argv[2])) : 15;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().string().size() > 11 && entry.path().string().rfind(".scene.json") == entry.path().string().size() - 11)
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());

  DiagnosticList diagnostics;
  auto base = scene::loadScene(dir + "/batching.scene.json", diagnostics);
  if (!base) return 1;
  timeScene(*base, frames);  // warm up: the first Vulkan device of a process starts slower
  const auto baseline = timeScene(*base, frames);
  if (!baseline) return 1;

  std::printf("## Frame time per example (512x512, median of %d frames)\n\n", frames);
  std::printf("| scene | draw calls | frame ms | vs batching |\n|---|---:|---:|---:|\n");
  for (const std::string& file : files) {
    auto s = scene::loadScene(file, diagnostics);
    if (!s) return 1;
    const auto t = timeScene(*s, frames);
    if (!t) return 1;
    std::printf("| %s | %zu | %.2f | %.2f |\n", fs::path(file).stem().stem().c_str(), t->draws, t->median * 1e3,
                t->median / baseline->median);
  }

  // One extra light on the batching scene's six objects, in each mode.
  scene::Scene pixel = *base, vertex = *base, sh = *base;
  pixel.lights.push_back(pointLight("Extra pixel light"));
  vertex.lights.push_back(pointLight("Extra vertex light"));
  vertex.pixelLightCount = 0;
  sh.lights.push_back(pointLight("Extra SH light"));
  sh.lights.back().type = scene::LightType::Spot;  // spot lights are never vertex lights
  sh.lights.back().renderMode = scene::RenderMode::NotImportant;
  const auto again = timeScene(*base, frames);
  const auto withPixel = timeScene(pixel, frames);
  const auto withVertex = timeScene(vertex, frames);
  const auto withSh = timeScene(sh, frames);
  if (!again || !withPixel || !withVertex || !withSh) return 1;
  std::printf("\n## Cost of one more light (batching scene, 6 objects)\n\n");
  std::printf("| configuration | draw calls | frame ms | vs no extra light |\n|---|---:|---:|---:|\n");
  const auto row = [&](const char* name, const Timing& t) {
    std::printf("| %s | %zu | %.2f | %.2f |\n", name, t.draws, t.median * 1e3, t.median / again->median);
  };
  row("no extra light", *again);
  row("+1 pixel light (ForwardAdd per object)", *withPixel);
  row("+1 vertex light (VERTEXLIGHT_ON)", *withVertex);
  row("+1 SH light", *withSh);
  return 0;
}
