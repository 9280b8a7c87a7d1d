// Numerical stability at the extremes (label `stability`, docs/TESTING.md):
// the tutorial shader rendered into an RGBA32F target with the validation
// layers on, over a sweep of light distances, intensities, ranges and spot
// angles and over degenerate geometry (zero-length and underflowing normals,
// zero-area triangles, a camera on the surface). Every frame must be free of
// NaN and Inf and match the double-precision reference (same model) sample by
// sample; an additive light must contribute exactly 0 at and beyond its range,
// approaching 0 continuously. A copy of the shader library without its guards
// must fail the same sweep.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>

#include "prism/compiler/compile_pipeline.h"
#include "prism/compiler/source_files.h"
#include "prism/reference/falloff.h"
#include "prism/runtime/frame_plan.h"
#include "prism/runtime/shader_library.h"
#include "prism/reference/reference_comparison.h"
#include "prism/runtime/renderer.h"
#include "prism/scene/unity_textures.h"
#include "run_command.h"

namespace fs = std::filesystem;

namespace prism::test {
namespace {

using scene::Vec3;

const std::string kTutorial = std::string(PRISM_SOURCE_DIR) + "/examples/tutorial/My First Lighting Shader.shader";
const std::string kFixtures = std::string(PRISM_SOURCE_DIR) + "/tests/fixtures/stability/";

// Tolerance of a sample against the reference, in target units (gamma
// scenes: gamma-space values, as the target holds them). Measured on lavapipe
// the worst samples are 2e-4 off where a spot cookie's edge or the falloff
// table's filter meets a steep gradient (the filter weights are quantized),
// 3e-4 relative elsewhere; the bound is 1e-3 relative to the value plus 1e-3
// of the light's intensity (a 1e4 light's pixels carry 1e4 times the absolute
// error of a unit light), about 4x the worst seen. Values within the display
// range must also agree to 1/255 after the clamp, as docs/VALIDATION.md asks.
constexpr double kRelativeTolerance = 1e-3;
constexpr double kAbsoluteTolerance = 1e-3;  // per unit of light intensity
constexpr double kStepsTolerance = 1;

// The same sweep with the shader compiled with --half (real 16-bit `half`:
// UnityLight's colour, direction and n.l, UnityIndirect and the attenuation).
// One rounding to half is 2^-11 relative; a light's colour, direction and n.l
// are each rounded once and the BRDF combines them, so the bound is 8 half
// ulps (4e-3) relative, plus the float bound, and 2/255 after the clamp.
constexpr double kHalfRelativeTolerance = 4e-3;
constexpr double kHalfStepsTolerance = 2;
// Below half's normal range (6.1e-5) values are subnormal, spaced 2^-24:
// a few of those spacings absolute.
constexpr double kHalfAbsoluteTolerance = 4.0 / (1 << 24);
// A light whose colour is beyond half's range saturates at HALF_MAX (the
// tutorial clamps before converting): such cases are checked for finite
// output only.
constexpr double kHalfMax = 65504;

struct Tolerance {
  double relative = kRelativeTolerance, absolute = 0, steps = kStepsTolerance;
  double largestLight = INFINITY;  // brighter lights are not compared per sample
};

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("prism-stability-test-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(p);
  return p;
}

struct Frame {
  scene::Image gpu;
  reference::ReferenceImage ref;
  reference::ComparisonMetrics metrics;
  std::vector<std::string> problems;  // render errors and validation messages
  size_t nonFinite = 0;
  size_t additiveDraws = 0;
  double worstExcess = 0;  // largest |gpu − ref| / allowed over compared pixels (≤ 1 passes)
  std::string worstAt;
};

// The tutorial shader compiled once per shader library (gamma space), rendered per scene.
class Sweep {
 public:
  explicit Sweep(const std::string& shaderlib, bool halfPrecision = false)
      : manifests_(scratch(fs::path(shaderlib).filename().string() + (halfPrecision ? "-half" : ""))),
        tolerance_(halfPrecision ? Tolerance{kHalfRelativeTolerance, kHalfAbsoluteTolerance, kHalfStepsTolerance, kHalfMax}
                                   : Tolerance{}) {
    CompileOptions compile;
    compile.halfPrecision = halfPrecision;
    compile.includes.shaderlibDir = shaderlib;
    compile.noteDescriptorLayouts = false;
    DiagnosticList d;
    auto compiled = compileShader(kTutorial, compile, d);
    ok_ = compiled && !d.hasErrors() && writeCompiledShader(*compiled, manifests_.string(), d);
    for (const Diagnostic& x : d) log_ += formatDiagnostic(x) + "\n";
  }
  ~Sweep() { fs::remove_all(manifests_); }
  bool ok() const { return ok_; }
  const Tolerance& tolerance() const { return tolerance_; }
  const std::string& log() const { return log_; }

  Frame render(const scene::Scene& s, double lightScale) const {
    Frame f;
    f.problems = nonFiniteUniforms(s);
    runtime::RendererOptions renderer;
    renderer.shaders.manifestDirectory = manifests_.string();
    runtime::RenderOptions options;
    options.floatTarget = true;
    DiagnosticList d;
    auto gpu = runtime::renderScene(s, renderer, options, d);
    for (const Diagnostic& x : d)
      if (x.severity == Severity::Error) f.problems.push_back("render: " + x.message);
    if (!gpu) return f;
    for (const std::string& m : gpu->validationMessages) f.problems.push_back("Vulkan validation: " + m);
    for (const runtime::DrawInfo& draw : gpu->draws) f.additiveDraws += draw.lightMode == "ForwardAdd";
    f.gpu = gpu->image;

    std::vector<reference::StandardMaterial> materials;
    for (const scene::Object& o : s.objects) {
      reference::StandardMaterial m;
      m.albedo = *scene::defaultTexture("white");
      m.metallic = o.material.numbers.at("_Metallic")[0];
      m.smoothness = o.material.numbers.at("_Smoothness")[0];
      materials.push_back(m);
    }
    DiagnosticList rd;
    auto ref = reference::renderReference(s, materials, {}, rd);
    if (!ref) {
      f.problems.push_back("reference failed");
      return f;
    }
    f.ref = *ref;
    const reference::ReferenceComparison c = reference::compareWithReference(f.gpu, f.ref, {tolerance_.steps, true});
    f.metrics = c.metrics;
    f.nonFinite = c.metrics.nonFinite;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const size_t p = static_cast<size_t>(y) * s.width + x;
        if (c.masked[p]) continue;
        const Vec3 r = f.ref.color[p];
        const float* g = f.gpu.texel(x, y);
        const double rs[3] = {r.x, r.y, r.z};
        for (int k = 0; k < 3; ++k) {
          const double allowed =
              tolerance_.relative * std::abs(rs[k]) + kAbsoluteTolerance * lightScale + tolerance_.absolute;
          const double excess = std::abs(g[k] - rs[k]) / allowed;
          if (!(excess <= f.worstExcess)) {
            f.worstExcess = std::isfinite(excess) ? excess : INFINITY;
            f.worstAt = "(" + std::to_string(x) + ", " + std::to_string(y) + ") gpu " + std::to_string(g[k]) +
                        " reference " + std::to_string(rs[k]);
          }
        }
      }
    return f;
  }

 private:
  // Every uniform the frame plan uploads must be finite as a float.
  std::vector<std::string> nonFiniteUniforms(const scene::Scene& s) const {
    std::vector<std::string> out;
    DiagnosticList d;
    const auto meshes = runtime::loadSceneMeshes(s, d);
    runtime::ShaderCache shaders(runtime::ShaderSources{{}, manifests_.string()});
    const auto plan = meshes ? runtime::planFrame(s, meshes->infos, shaders, {}, d) : std::nullopt;
    if (!plan) return {"cannot plan the frame"};
    const auto check = [&](const std::string& name, double v) {
      if (!(std::abs(v) <= std::numeric_limits<float>::max())) out.push_back("uniform " + name + " is not finite in float");
    };
    for (const runtime::PlannedDraw& draw : plan->draws) {
      for (const auto& [name, values] : draw.values)
        for (double v : values) check(name, v);
      for (const auto& [name, m] : draw.matrices)
        for (const auto& column : m.m)
          for (double v : column) check(name, v);
    }
    return out;
  }

  fs::path manifests_;
  Tolerance tolerance_;
  bool ok_ = false;
  std::string log_;
};

const Sweep& shippedLibrary() {
  static const Sweep sweep(std::string(PRISM_SOURCE_DIR "/shaderlib"));
  return sweep;
}

scene::Material tutorialMaterial(double metallic = 0, double smoothness = 0.5) {
  scene::Material m;
  m.shader = kTutorial;
  m.numbers["_Tint"] = {1, 1, 1, 1};
  m.numbers["_Metallic"] = {metallic};
  m.numbers["_Smoothness"] = {smoothness};
  m.textures["_MainTex"] = "white";
  return m;
}

// A plane on y = 0 seen from straight above, black background, no ambient and
// no main light: every value in the frame is the additive lights' own.
// Odd sizes put the centre pixel on the optical axis, over the origin.
scene::Scene planeFromAbove(int size = 17, double planeScale = 1) {
  scene::Scene s;
  s.width = s.height = size;
  s.colorSpace = scene::ColorSpace::Gamma;
  s.camera.position = {0, 2, 0};
  s.camera.rotation = {90, 0, 0};
  s.camera.nearPlane = 0.01;
  s.camera.farPlane = 100;
  s.camera.background = {0, 0, 0, 1};
  s.ambient.color = {0, 0, 0};
  scene::Object plane;
  plane.name = "Plane";
  plane.mesh.primitive = "plane";
  plane.scale = {planeScale, 1, planeScale};
  plane.material = tutorialMaterial();
  s.objects.push_back(plane);
  return s;
}

scene::Light pointLight(Vec3 position, double range, double intensity) {
  scene::Light l;
  l.name = "Point";
  l.type = scene::LightType::Point;
  l.position = position;
  l.range = range;
  l.intensity = intensity;
  l.color = {1, 0.9, 0.8};
  l.renderMode = scene::RenderMode::Important;
  return l;
}

scene::Light spotDown(double height, double angle, double range, double intensity) {
  scene::Light l = pointLight({0, height, 0}, range, intensity);
  l.name = "Spot";
  l.type = scene::LightType::Spot;
  l.rotation = {90, 0, 0};
  l.spotAngle = angle;
  return l;
}

struct SweepCase {
  std::string name;
  scene::Scene scene;
  double lightScale = 1;         // for the absolute tolerance
  bool allZero = false;          // every pixel exactly 0: nothing within range
  bool expectAdditive = true;    // the light must reach the plane (a ForwardAdd draw)
  bool comparePerSample = true;  // ill-conditioned cases only check finiteness
};

std::vector<SweepCase> sweepCases() {
  std::vector<SweepCase> cases;
  const double range = 10, eps = 1e-4;
  const auto point = [&](std::string name, double height, double r, double intensity, bool allZero = false,
                         bool additive = true) {
    scene::Scene s = planeFromAbove();
    s.lights.push_back(pointLight({0, height, 0}, r, intensity));
    cases.push_back({std::move(name), s, std::max(intensity, 1e-6), allZero, additive});
  };
  // Light-to-surface distance (the centre pixel is the nearest point).
  point("distance 0 (light on the surface)", 0, range, 1);
  point("distance 1e-6", 1e-6, range, 1);
  point("distance range - eps", range * (1 - eps), range, 1, true);
  point("distance range", range, range, 1, true, false);
  point("distance range + eps", range * (1 + eps), range, 1, true, false);
  point("distance 1e4 (range 2e4)", 1e4, 2e4, 1e8);
  point("distance 1e6 (range 2e6)", 1e6, 2e6, 1e12);
  point("distance 1e4 (range 10)", 1e4, range, 1, true, false);
  // Intensity (0 is no light at all: the runtime skips it).
  point("intensity 0", 1, range, 0, true, false);
  point("intensity 1e-6", 1, range, 1e-6);
  point("intensity 1", 1, range, 1);
  point("intensity 1e4", 1, range, 1e4);
  // Ranges: tiny ones make 1/range² overflow float in the shader.
  point("range 1e-6", 1e-7, 1e-6, 1);
  {
    // Off the pixel centres: a range under float's resolution of the position
    // (1e-7 of it) cannot be resolved, only stay finite and 0 outside.
    scene::Scene s = planeFromAbove();
    s.lights.push_back(pointLight({0.03, 1e-21, 0.03}, 1e-20, 1));
    cases.push_back({"range 1e-20", s, 1, true, true});
  }
  point("range 1e-30", 0, 1e-30, 1);
  point("range 1e10", 1, 1e10, 1);
  point("range 1e30", 1, 1e30, 1);
  // Vertex lights (not important point lights, ForwardBase VERTEXLIGHT_ON):
  // one exactly on a vertex of the plane (its centre), one with a tiny range.
  for (double r : {range, 1e-30}) {
    scene::Scene s = planeFromAbove();
    s.ambient.color = {0.1, 0.1, 0.1};
    scene::Light l = pointLight({0, 0, 0}, r, 1);
    l.renderMode = scene::RenderMode::NotImportant;
    s.lights.push_back(l);
    scene::Light far = pointLight({0.5, 1, 0.5}, range, 1);
    far.renderMode = scene::RenderMode::NotImportant;
    s.lights.push_back(far);
    cases.push_back({"vertex light on a vertex, range " + std::string(r < 1 ? "1e-30" : "10"), s, 1, false, false});
  }
  // Spot cones.
  for (double angle : {1.0, 90.0, 179.0}) {
    scene::Scene s = planeFromAbove();
    s.lights.push_back(spotDown(1, angle, range, 1));
    cases.push_back({"spot angle " + std::to_string(static_cast<int>(angle)), s, 1});
  }
  {
    scene::Scene s = planeFromAbove();
    s.lights.push_back(spotDown(0, 179, range, 1));  // on the surface: c.w = 0 on the whole plane
    cases.push_back({"spot 179 on the surface", s, 1, true, true});
  }
  // World normals whose squared length leaves float's range: a plane's y
  // scale does not move its points (y = 0) but scales the world normal by
  // 1/scale (the inverse transpose). 1e20: |n|² = 1e-40, a denormal (flushed
  // to 0 by lavapipe); 1e-20: |n|² = 1e40 overflows.
  for (double scaleY : {1e20, 1e-20}) {
    scene::Scene s = planeFromAbove();
    s.objects[0].scale.y = scaleY;
    s.lights.push_back(pointLight({0.3, 1, 0.2}, range, 1));
    cases.push_back({"normal scaled by " + std::string(scaleY > 1 ? "1e-20" : "1e20"), s, 1});
  }
  // Interpolated normal through zero length (opposed vertex normals).
  {
    scene::Scene s = planeFromAbove(17);
    s.objects[0].mesh = {"", kFixtures + "opposed-normals.obj"};
    s.lights.push_back(pointLight({0.3, 1, 0.2}, range, 1));
    s.ambient.color = {0.2, 0.2, 0.2};
    SweepCase c{"zero-length interpolated normal", s, 1};
    c.comparePerSample = false;  // the direction of a near-zero vector is rounding noise
    cases.push_back(c);
  }
  // Zero-area triangles among real ones.
  {
    scene::Scene s = planeFromAbove();
    s.objects[0].mesh = {"", kFixtures + "degenerate-triangles.obj"};
    s.lights.push_back(pointLight({0, 0.5, 0}, range, 1));
    cases.push_back({"degenerate triangles", s, 1});
  }
  // The camera on the surface: on the plane, looking along it at a sphere
  // resting on it; the plane is seen exactly edge-on.
  {
    scene::Scene s = planeFromAbove();
    s.camera.position = {0, 0, -3};
    s.camera.rotation = {0, 0, 0};
    scene::Object sphere = s.objects[0];
    sphere.name = "Sphere";
    sphere.mesh.primitive = "sphere";
    sphere.position = {0, 0.5, 0};
    sphere.scale = {1, 1, 1};
    s.objects.push_back(sphere);
    s.lights.push_back(pointLight({0.5, 1.5, -1}, range, 1));
    cases.push_back({"camera on the surface", s, 1});
  }
  return cases;
}

void expectStable(const SweepCase& c, const Frame& f, const Tolerance& tolerance = {}) {
  EXPECT_TRUE(f.problems.empty()) << c.name << ": " << (f.problems.empty() ? "" : f.problems.front());
  EXPECT_EQ(f.nonFinite, 0u) << c.name;
  if (c.expectAdditive) {
    EXPECT_GT(f.additiveDraws, 0u) << c.name << ": the light should reach the plane";
  }
  if (c.allZero) {
    size_t nonZero = 0;
    for (size_t i = 0; i < f.gpu.pixels.size(); ++i)
      if (i % 4 != 3 && f.gpu.pixels[i] != 0.0f) ++nonZero;
    EXPECT_EQ(nonZero, 0u) << c.name << ": a light out of range must add exactly 0";
  }
  if (c.comparePerSample && c.lightScale <= tolerance.largestLight) {
    EXPECT_LE(f.worstExcess, 1.0) << c.name << ": worst sample " << f.worstAt;
    EXPECT_LE(f.metrics.maxSteps, tolerance.steps) << c.name;
  }
}

TEST(Stability, HalfPrecisionVariantsAreFiniteAndWithinHalfOfTheReference) {
  const Sweep sweep(std::string(PRISM_SOURCE_DIR "/shaderlib"), true);
  ASSERT_TRUE(sweep.ok()) << sweep.log();
  double worst = 0, worstSteps = 0;
  for (const SweepCase& c : sweepCases()) {
    const Frame f = sweep.render(c.scene, c.lightScale);
    expectStable(c, f, sweep.tolerance());
    if (c.comparePerSample && c.lightScale <= kHalfMax) worst = std::max(worst, f.worstExcess), worstSteps = std::max(worstSteps, f.metrics.maxSteps);
  }
  RecordProperty("worstExcess", std::to_string(worst));
  RecordProperty("worstSteps", std::to_string(worstSteps));
  std::printf("half sweep: worst sample at %.2f of its bound, worst %.3f/255\n", worst, worstSteps);
}

TEST(Stability, TheExtremeSweepIsFiniteAndMatchesTheReference) {
  const Sweep& sweep = shippedLibrary();
  ASSERT_TRUE(sweep.ok()) << sweep.log();
  for (const SweepCase& c : sweepCases()) {
    const Frame f = sweep.render(c.scene, c.lightScale);
    expectStable(c, f);
  }
}

// The centre pixel lies straight under a light at height 1: as the range
// shrinks towards 1, only the falloff changes there (t = 1/range²). Its value
// must fall monotonically, by no more than the falloff's slope allows, reach
// exactly 0 at t = 1 and stay 0 beyond.
TEST(Stability, AttenuationFallsContinuouslyToExactlyZeroAtTheRange) {
  const Sweep& sweep = shippedLibrary();
  ASSERT_TRUE(sweep.ok()) << sweep.log();
  const std::vector<double> ts = {0.5, 0.6, 0.64, 0.7, 0.8, 0.9, 0.95, 0.99, 0.995, 0.999, 0.9995, 1, 1 + 1e-6, 1.01, 2};
  const int size = 9, centre = size / 2;
  double previous = INFINITY, previousT = 0, scale = 0;
  for (double t : ts) {
    scene::Scene s = planeFromAbove(size);
    s.lights.push_back(pointLight({0, 1, 0}, 1 / std::sqrt(t), 1));
    const Frame f = sweep.render(s, 1);
    ASSERT_TRUE(f.problems.empty()) << f.problems.front();
    ASSERT_EQ(f.nonFinite, 0u);
    const double v = f.gpu.texel(centre, centre)[0];
    if (scale == 0) scale = v / reference::exactFalloff(t);  // the light's value at full strength
    if (t >= 1) {
      EXPECT_EQ(v, 0.0) << "t = " << t;
    } else {
      EXPECT_LE(v, previous) << "t = " << t;
      // |f'| ≤ 0.25 on [0.5, 1]; the table's filter adds at most 2e-4.
      if (std::isfinite(previous)) {
        EXPECT_LE(previous - v, scale * (0.25 * (t - previousT) + 2e-4)) << "t = " << t;
      }
    }
    if (t > 0.999 && t < 1) {
      EXPECT_LE(v, scale * 2e-4) << "no step at the range: t = " << t;
    }
    previous = v;
    previousT = t;
  }
}

// The same sweep with the shader library's normal rescaling removed (plain
// normalize, as before): the underflowing and overflowing world normals must
// fail it.
TEST(Stability, AShaderLibraryWithoutTheGuardsFailsTheSweep) {
  const fs::path lib = scratch("unguarded-shaderlib");
  fs::copy(std::string(PRISM_SOURCE_DIR "/shaderlib"), lib, fs::copy_options::recursive);
  const fs::path cg = lib / "UnityCG.cginc";
  std::string text = readFileOrEmpty(cg.string());
  const std::string guarded = "return PrismNormalizeAnyLength(mul(norm, (float3x3)unity_WorldToObject));";
  const size_t at = text.find(guarded);
  ASSERT_NE(at, std::string::npos) << "the guard moved; update this test";
  text.replace(at, guarded.size(), "return normalize(mul(norm, (float3x3)unity_WorldToObject));");
  writeFile(cg.string(), text);
  {
    const Sweep unguarded(lib.string());
    ASSERT_TRUE(unguarded.ok()) << unguarded.log();
    size_t failing = 0;
    for (const SweepCase& c : sweepCases()) {
      if (c.name.rfind("normal scaled", 0) != 0) continue;
      const Frame f = unguarded.render(c.scene, c.lightScale);
      failing += f.nonFinite > 0 || f.worstExcess > 1;
    }
    EXPECT_EQ(failing, 2u);
  }
  fs::remove_all(lib);
}

// Without the clamp to HALF_MAX, a half build turns a light brighter than
// half can hold into infinity: the half sweep must see it.
TEST(Stability, AHalfBuildWithoutTheRangeClampFailsTheSweep) {
  const fs::path lib = scratch("unclamped-shaderlib");
  fs::copy(std::string(PRISM_SOURCE_DIR "/shaderlib"), lib, fs::copy_options::recursive);
  const fs::path support = lib / "HLSLSupport.cginc";
  std::string text = readFileOrEmpty(support.string());
  const std::string clamp = "#define PrismHalfRange(x) min((x), HALF_MAX)";
  const size_t at = text.find(clamp);
  ASSERT_NE(at, std::string::npos) << "the clamp moved; update this test";
  text.replace(at, clamp.size(), "#define PrismHalfRange(x) (x)");
  writeFile(support.string(), text);
  {
    const Sweep unclamped(lib.string(), true);
    ASSERT_TRUE(unclamped.ok()) << unclamped.log();
    size_t nonFinite = 0;
    for (const SweepCase& c : sweepCases())
      if (c.lightScale > kHalfMax) nonFinite += unclamped.render(c.scene, c.lightScale).nonFinite;
    EXPECT_GT(nonFinite, 0u);
  }
  fs::remove_all(lib);
}

}  // namespace
}  // namespace prism::test
