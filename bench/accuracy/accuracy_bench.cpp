// The speed/accuracy trade (docs/ACCURACY.md): scenes of 1, 2, 4, 8 and 16
// lights of mixed type over three spheres and a plane, rendered on the Vulkan
// device in each lighting configuration, timed against the all-pixel
// configuration of the same scene in the same run, and compared with the
// reference's ground truth (every light per pixel, exact falloff), edges
// masked.
//
//   build/bin/prism_accuracy_bench [frames] [out.csv] [plot.png] [rounds]
//   build/bin/prism_accuracy_bench --plot in.csv plot.png   (draws a measured CSV again)

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "accuracy_plot.h"
#include "prism/reference/reference_comparison.h"
#include "prism/runtime/renderer.h"
#include "prism/scene/unity_textures.h"
#include "prism/scene/sampling.h"
#include "prism/tools/compiling_shader_provider.h"
#include "timed_frames.h"

using namespace prism;
using scene::Vec3;

namespace {

const std::string kTutorial = "examples/tutorial/My First Lighting Shader.shader";

scene::Material material(Vec3 tint, double metallic, double smoothness) {
  scene::Material m;
  m.shader = kTutorial;
  m.numbers["_Tint"] = {tint.x, tint.y, tint.z, 1};
  m.numbers["_Metallic"] = {metallic};
  m.numbers["_Smoothness"] = {smoothness};
  m.textures["_MainTex"] = "white";
  return m;
}

// Lights cycle point, spot, point, directional: half of them point lights
// (which can become vertex lights), every spot with the default cookie.
scene::Scene sceneWithLights(int lights, int size) {
  scene::Scene s;
  s.width = s.height = size;
  s.camera.position = {0, 2.2, -5.5};
  s.camera.rotation = {20, 0, 0};
  s.ambient.color = {0.08, 0.08, 0.1};
  const auto object = [&](const char* name, const char* primitive, Vec3 at, Vec3 scale, scene::Material m) {
    scene::Object o;
    o.name = name;
    o.mesh.primitive = primitive;
    o.position = at;
    o.scale = scale;
    o.material = std::move(m);
    s.objects.push_back(o);
  };
  object("Floor", "plane", {0, 0, 0}, {0.6, 1, 0.6}, material({0.8, 0.8, 0.8}, 0, 0.3));
  object("Left", "sphere", {-1.3, 0.6, 0}, {1.2, 1.2, 1.2}, material({0.9, 0.3, 0.2}, 0, 0.6));
  object("Middle", "sphere", {0, 0.6, 0.8}, {1.2, 1.2, 1.2}, material({0.9, 0.8, 0.5}, 1, 0.7));
  object("Right", "sphere", {1.3, 0.6, 0}, {1.2, 1.2, 1.2}, material({0.2, 0.5, 0.9}, 0, 0.4));
  const Vec3 colors[] = {{1, 0.8, 0.6}, {0.6, 0.8, 1}, {1, 1, 1}, {0.8, 1, 0.7}};
  for (int i = 0; i < lights; ++i) {
    scene::Light l;
    l.name = "Light " + std::to_string(i);
    const double a = 6.2831853 * i / std::max(lights, 1);
    l.position = {2.2 * std::cos(a), 1.2 + 0.3 * (i % 3), 2.2 * std::sin(a) - 0.3};
    l.color = colors[i % 4];
    l.range = 4 + (i % 3);
    l.intensity = i == 0 ? 1.0 : 0.6;
    switch (i % 4) {
      case 0:
      case 2: l.type = scene::LightType::Point; break;
      case 1:
        l.type = scene::LightType::Spot;
        l.spotAngle = 50;
        l.rotation = {55, -std::atan2(l.position.x, -l.position.z) * 57.29578, 0};
        break;
      case 3:
        l.type = scene::LightType::Directional;
        l.rotation = {40.0 + 5 * i, 30.0 * i, 0};
        l.intensity = 0.35;
        break;
    }
    s.lights.push_back(l);
  }
  return s;
}

struct Configuration {
  std::string name;
  int pixelLights = 64;
  int vertexLights = 4;
  int falloffSize = 1024;
  scene::TexelPrecision falloffPrecision = scene::TexelPrecision::Float32;
  bool halfPrecision = false;  // prism compile --half: real 16-bit half in the lighting
  MarkerShape shape = MarkerShape::Circle;  // in the plot: light counts circles, falloff 8-bit squares and
  int colour = 0;                           // 16f diamonds coloured by size, half triangles
};

std::vector<Configuration> configurations() {
  const scene::TexelPrecision f32 = scene::TexelPrecision::Float32;
  const MarkerShape circle = MarkerShape::Circle;
  std::vector<Configuration> out = {{"all pixel", 64, 4, 1024, f32, false, circle, 0},
                                    {"pixel 4", 4, 4, 1024, f32, false, circle, 1},
                                    {"pixel 1", 1, 4, 1024, f32, false, circle, 2},
                                    {"pixel 0", 0, 4, 1024, f32, false, circle, 3},
                                    {"SH only", 0, 0, 1024, f32, false, circle, 5}};
  const std::pair<int, int> sizes[] = {{16, 5}, {64, 1}, {256, 4}, {1024, 6}};  // size, colour
  for (auto [size, colour] : sizes)
    for (auto [precision, label] : {std::pair{scene::TexelPrecision::Unorm8, "8-bit"}, std::pair{scene::TexelPrecision::Float16, "16f"}})
      out.push_back({"all pixel, falloff " + std::to_string(size) + " " + label, 64, 4, size, precision, false,
                     precision == scene::TexelPrecision::Unorm8 ? MarkerShape::Square : MarkerShape::Diamond, colour});
  out.push_back({"all pixel, half", 64, 4, 1024, f32, true, MarkerShape::Triangle, 0});
  out.push_back({"pixel 4, half", 4, 4, 1024, f32, true, MarkerShape::Triangle, 1});
  return out;
}

struct Row {
  int lights = 0;
  std::string configuration;
  MarkerShape shape = MarkerShape::Circle;
  int colour = 0;
  std::vector<double> roundMs;  // each round's median
  double ratioLow = 0, ratioHigh = 0;  // the smallest and largest of the rounds' ratios
  size_t drawCalls = 0;
  double frameMs = 0, ratio = 0;
  std::vector<double> frameSeconds;  // every timed frame of every round
  reference::ComparisonMetrics error;
};

double medianMs(std::vector<double> seconds) {
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2] * 1e3;
}

std::optional<Row> measure(const scene::Scene& base, const Configuration& c, int frames,
                           const reference::ReferenceImage* truth) {
  scene::Scene s = base;
  s.pixelLightCount = c.pixelLights;
  s.vertexLightCount = c.vertexLights;
  CompileOptions compile;
  compile.includes.shaderlibDir = PRISM_BUILD_TREE_SHADERLIB_DIR;
  compile.halfPrecision = c.halfPrecision;
  tools::CompilingShaderProvider compiler(compile);
  runtime::RendererOptions setup;
  setup.shaders.provider = &compiler;
  setup.device.validation = false;  // timing without the layers
  runtime::Renderer renderer(setup);
  runtime::RenderOptions options;
  options.floatTarget = true;
  options.falloffTableSize = c.falloffSize;
  options.falloffPrecision = c.falloffPrecision;
  DiagnosticList diagnostics;
  std::vector<double> frameSeconds;
  auto result = bench::renderTimed(renderer, s, options, frames, frameSeconds, diagnostics);
  if (!result) {
    for (const Diagnostic& d : diagnostics) std::fprintf(stderr, "%s\n", formatDiagnostic(d).c_str());
    return std::nullopt;
  }
  Row r;
  r.configuration = c.name;
  r.shape = c.shape;
  r.colour = c.colour;
  r.roundMs = {medianMs(frameSeconds)};
  r.drawCalls = result->stats.drawCalls;
  r.frameSeconds = frameSeconds;
  if (truth) r.error = reference::compareWithReference(result->image, *truth, {1, true}).metrics;
  return r;
}

// The plot of a CSV this program wrote, its markers from configurations() by name.
int plotFromCsv(const std::string& csvPath, const std::string& plotPath) {
  std::ifstream csv(csvPath);
  std::string line;
  std::getline(csv, line);  // header
  std::vector<PlotPoint> points;
  while (std::getline(csv, line)) {
    const size_t open = line.find('"'), close = line.find('"', open + 1);
    if (open == std::string::npos || close == std::string::npos) continue;
    PlotPoint p;
    p.lights = std::atoi(line.c_str());
    p.configuration = line.substr(open + 1, close - open - 1);
    size_t drawCalls = 0;
    double frameMs = 0, meanLinear = 0, maxLinear = 0;
    if (std::sscanf(line.c_str() + close + 1, ",%zu,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &drawCalls, &frameMs, &p.timeRatio,
                    &p.ratioLow, &p.ratioHigh, &meanLinear, &maxLinear, &p.meanSteps) != 8)
      continue;
    for (const Configuration& c : configurations())
      if (c.name == p.configuration) p.shape = c.shape, p.colour = c.colour;
    points.push_back(p);
  }
  DiagnosticList d;
  return !points.empty() && writeAccuracyPlot(points, plotPath, d) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--plot") return plotFromCsv(argv[2], argv[3]);
  const int frames = argc > 1 ? std::max(3, std::atoi(argv[1])) : 15;
  const std::string csvPath = argc > 2 ? argv[2] : "accuracy.csv";
  const std::string plotPath = argc > 3 ? argv[3] : "accuracy-plot.png";
  // Every configuration is measured once per round, rounds one after the
  // other, so a slow spell of the machine spreads over all of them; a row's
  // time is the median of all its frames.
  const int rounds = argc > 4 ? std::max(1, std::atoi(argv[4])) : 3;
  const int size = 256;
  std::vector<Row> rows;
  // Each scene and its ground truth once; the truth is the expensive part.
  struct LitScene {
    int lights;
    scene::Scene scene;
    reference::ReferenceImage truth;
  };
  std::vector<LitScene> scenes;
  for (int lights : {1, 2, 4, 8, 16}) {
    scene::Scene s = sceneWithLights(lights, size);
    std::vector<reference::StandardMaterial> materials;
    for (const scene::Object& o : s.objects) {
      reference::StandardMaterial m;
      m.albedo = *scene::defaultTexture("white");
      const auto& tint = o.material.numbers.at("_Tint");
      m.tint = {tint[0], tint[1], tint[2]};
      m.metallic = o.material.numbers.at("_Metallic")[0];
      m.smoothness = o.material.numbers.at("_Smoothness")[0];
      materials.push_back(m);
    }
    reference::ReferenceOptions truthOptions;
    truthOptions.lighting = reference::LightingApproximations::groundTruth();
    DiagnosticList d;
    auto truth = reference::renderReference(s, materials, truthOptions, d);
    if (!truth) return 1;
    scenes.push_back({lights, std::move(s), std::move(*truth)});
  }
  // The error is deterministic: measured in the first round; later rounds add frame times.
  for (int round = 0; round < rounds; ++round) {
    size_t row = 0;
    for (const LitScene& lit : scenes) {
      for (const Configuration& c : configurations()) {
        if (round == 0 && row == 0) measure(lit.scene, c, frames, nullptr);  // warm-up: the first device starts slower
        auto r = measure(lit.scene, c, frames, round == 0 ? &lit.truth : nullptr);
        if (!r) return 1;
        r->lights = lit.lights;
        if (round == 0) {
          rows.push_back(*r);
        } else {
          std::vector<double>& all = rows[row].frameSeconds;
          all.insert(all.end(), r->frameSeconds.begin(), r->frameSeconds.end());
          rows[row].roundMs.push_back(r->roundMs[0]);
        }
        ++row;
      }
    }
  }
  double allPixelMs = 0;
  const Row* allPixel = nullptr;  // of the same scene: it comes first
  for (Row& r : rows) {
    r.frameMs = medianMs(r.frameSeconds);
    if (r.configuration == "all pixel") allPixelMs = r.frameMs, allPixel = &r;
    r.ratio = r.frameMs / allPixelMs;
    // The spread over rounds: each round's ratio against that round's all pixel.
    r.ratioLow = r.ratioHigh = r.ratio;
    for (size_t k = 0; k < r.roundMs.size(); ++k) {
      const double ratio = r.roundMs[k] / allPixel->roundMs[k];
      r.ratioLow = k == 0 ? ratio : std::min(r.ratioLow, ratio);
      r.ratioHigh = k == 0 ? ratio : std::max(r.ratioHigh, ratio);
    }
    std::fprintf(stderr, "%2d lights  %-32s %3zu draws  %7.2f ms  x%.2f  mean %.4f max %.2f steps\n", r.lights,
                 r.configuration.c_str(), r.drawCalls, r.frameMs, r.ratio, r.error.meanSteps, r.error.maxSteps);
  }
  std::ofstream csv(csvPath);
  csv << "lights,configuration,draw_calls,frame_ms,time_vs_all_pixel,time_vs_all_pixel_min,time_vs_all_pixel_max,"
         "mean_linear,max_linear,mean_steps,max_steps\n";
  std::vector<PlotPoint> points;
  for (const Row& r : rows) {
    char line[400];
    std::snprintf(line, sizeof line, "%d,\"%s\",%zu,%.3f,%.3f,%.3f,%.3f,%.6f,%.6f,%.4f,%.3f\n", r.lights,
                  r.configuration.c_str(), r.drawCalls, r.frameMs, r.ratio, r.ratioLow, r.ratioHigh, r.error.meanLinear, r.error.maxLinear, r.error.meanSteps,
                  r.error.maxSteps);
    csv << line;
    points.push_back({r.configuration, r.shape, r.colour, r.lights, r.ratio, r.ratioLow, r.ratioHigh, r.error.meanSteps});
  }
  DiagnosticList d;
  if (!writeAccuracyPlot(points, plotPath, d)) return 1;
  return 0;
}
