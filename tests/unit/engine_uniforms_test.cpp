// Engine-set uniforms (runtime/engine_uniforms.h, docs/UNITY.md): the table's
// values for a known camera; a render of a shader that encodes them into the
// pixels of a 16 x 1 target, against values computed here from the table's
// formulas; the warning for a uniform nobody sets, exactly and once per
// shader; the validation layer's performance warnings as warnings and its
// errors as failures.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "prism/runtime/engine_uniforms.h"
#include "prism/runtime/frame_plan.h"
#include "prism/scene/color_space.h"
#include "prism/scene/png.h"
#include "prism/tools/compiling_shader_provider.h"
#include "run_command.h"

namespace prism::test {
namespace {

namespace fs = std::filesystem;
using scene::Mat4;
using scene::Vec3;
using scene::Vec4;

const std::string kFixture = "tests/fixtures/render/engine-uniforms.scene.json";
const std::string kWarning =
    "tests/fixtures/render/engine-uniforms.shader: warning: shader 'Tests/Render/Engine Uniforms' reads uniform "
    "'_NotSetByAnyone', which is neither a material property nor set by the engine (docs/UNITY.md): it stays 0\n";

std::string messages(const DiagnosticList& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += formatDiagnostic(d) + "\n";
  return out;
}

scene::Scene fixtureScene() {
  DiagnosticList d;
  auto s = scene::loadScene(std::string(sourceDir()) + "/" + kFixture, d);
  EXPECT_TRUE(s) << messages(d);
  return s ? *s : scene::Scene{};
}

void expectNear(const std::vector<double>& actual, const std::vector<double>& expected, double tolerance = 1e-12) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

void expectNear(const Mat4& a, const Mat4& b, double tolerance = 1e-9) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a.at(r, c), b.at(r, c), tolerance) << "element " << r << ", " << c;
}

Mat4 flipZ() { return scene::scaling({1, 1, -1}); }

TEST(EngineUniforms, TableValuesForAKnownCamera) {
  const scene::Scene s = fixtureScene();  // 16 x 1, near 0.5, far 20, t = 2, dt = 0.05, linear fog 2..10
  const runtime::EngineUniformValues frame = runtime::frameUniforms(s);
  const auto& v = frame.values;
  const auto& m = frame.matrices;
  expectNear(v.at("_Time"), {0.1, 2, 4, 6});
  expectNear(v.at("_SinTime"), {std::sin(0.25), std::sin(0.5), std::sin(1.0), std::sin(2.0)});
  expectNear(v.at("_CosTime"), {std::cos(0.25), std::cos(0.5), std::cos(1.0), std::cos(2.0)});
  expectNear(v.at("unity_DeltaTime"), {0.05, 20, 0.05, 20});
  expectNear(v.at("_ScreenParams"), {16, 1, 1 + 1.0 / 16, 2});
  expectNear(v.at("_ProjectionParams"), {1, 0.5, 20, 0.05});
  expectNear(v.at("_ZBufferParams"), {-39, 40, -39.0 / 20, 2});
  expectNear(v.at("_WorldSpaceCameraPos"), {1, 2, -4});
  expectNear(v.at("unity_FogColor"), {0.25, 0.5, 0.75, 1});
  expectNear(v.at("unity_FogParams"), {0.2 / std::sqrt(std::log(2.0)), 0.2 / std::log(2.0), -0.125, 1.25});
  expectNear(v.at("unity_ColorSpaceDielectricSpec"), {0.220916301, 0.220916301, 0.220916301, 1 - 0.220916301});
  expectNear(v.at("unity_AmbientSky"), {0.2, 0.4, 0.6, 1}, 1e-9);  // gamma: the colour as written
  expectNear(v.at("glstate_lightmodel_ambient"), {0.1, 0.2, 0.3, 0.5}, 1e-9);
  expectNear(v.at("_LightShadowData"), {1, 1, 0, 1});

  // Unity's view space looks down −Z; P · V is the clip transform Prism draws with.
  const Mat4 camera = scene::trs(s.camera.position, s.camera.rotation, {1, 1, 1});
  expectNear(m.at("unity_MatrixV"), flipZ() * scene::inverse(camera));
  expectNear(m.at("unity_MatrixVP"),
             scene::perspective(50, 16, 0.5, 20) * scene::inverse(camera));
  expectNear(m.at("glstate_matrix_projection") * m.at("unity_MatrixV"), m.at("unity_MatrixVP"));
  expectNear(m.at("unity_CameraToWorld"), camera);
  const Vec3 ahead = scene::transformPoint(camera, {0, 0, 5});
  EXPECT_NEAR(scene::transformPoint(m.at("unity_MatrixV"), ahead).z, -5, 1e-9);
  // OpenGL's convention: cot(fov/2) on the diagonal, w = −z.
  EXPECT_NEAR(m.at("unity_CameraProjection").at(1, 1), 1 / std::tan(25 * scene::kPi / 180), 1e-12);
  EXPECT_EQ(m.at("unity_CameraProjection").at(3, 2), -1);

  // Clip planes: a point ahead is inside all six; one behind the camera is outside the near plane.
  const std::vector<double>& planes = v.at("unity_CameraWorldClipPlanes");
  ASSERT_EQ(planes.size(), 24u);
  auto side = [&](int plane, Vec3 p) { return planes[plane * 4] * p.x + planes[plane * 4 + 1] * p.y + planes[plane * 4 + 2] * p.z + planes[plane * 4 + 3]; };
  for (int plane = 0; plane < 6; ++plane) EXPECT_GT(side(plane, ahead), 0) << "plane " << plane;
  EXPECT_LT(side(4, scene::transformPoint(camera, {0, 0, -1})), 0);
  EXPECT_NEAR(side(4, scene::transformPoint(camera, {0, 0, 0.5})), 0, 1e-9);  // on the near plane
  EXPECT_NEAR(side(5, scene::transformPoint(camera, {0, 0, 20})), 0, 1e-9);   // on the far plane

  // A mirroring transform.
  const Mat4 mirror = scene::trs({0, 0, 0}, {0, 0, 0}, {-1, 1, 1});
  expectNear(runtime::objectUniforms(s, mirror).values.at("unity_WorldTransformParams"), {0, 0, 0, -1});

  scene::Scene linear = s;
  linear.colorSpace = scene::ColorSpace::Linear;
  const auto l = runtime::frameUniforms(linear).values;
  expectNear(l.at("unity_ColorSpaceDielectricSpec"), {0.04, 0.04, 0.04, 0.96});
  expectNear(l.at("unity_ColorSpaceGrey"), {0.214041144, 0.214041144, 0.214041144, 0.5});
  expectNear(l.at("unity_ColorSpaceLuminance"), {0.0396819152, 0.458021790, 0.00609653955, 1});
  EXPECT_NEAR(l.at("unity_FogColor")[1], scene::srgbToLinear(0.5), 1e-12);
}

TEST(EngineUniforms, SceneTimeAndFogAreReadWithLocatedErrors) {
  DiagnosticList d;
  auto s = scene::parseScene(R"({"time": {"seconds": 3.5, "delta": 0.02},
                                 "fog": {"mode": "exp", "color": [1, 0, 0], "density": 0.5}})",
                             "t.scene.json", d);
  ASSERT_TRUE(s) << messages(d);
  EXPECT_EQ(s->time.seconds, 3.5);
  EXPECT_EQ(s->time.delta, 0.02);
  EXPECT_TRUE(s->fog.enabled);
  EXPECT_EQ(s->fog.mode, scene::FogMode::Exp);
  EXPECT_EQ(s->fog.color.w, 1);
  EXPECT_EQ(s->fog.end, 300);  // Unity's default
  auto defaults = scene::parseScene("{}", "t.scene.json", d);
  ASSERT_TRUE(defaults);
  EXPECT_FALSE(defaults->fog.enabled);
  EXPECT_EQ(defaults->fog.mode, scene::FogMode::Exp2);

  d = {};
  EXPECT_FALSE(scene::parseScene(R"({"time": {"delta": 0}, "fog": {"mode": "fast", "start": 5, "end": 5}})",
                                 "t.scene.json", d));
  EXPECT_EQ(messages(d),
            "t.scene.json: error: /time/delta: must be between 1e-06 and 1e+06, got 0\n"
            "t.scene.json: error: /fog/mode: unknown fog mode 'fast' (linear, exp, exp2)\n"
            "t.scene.json: error: /fog/end: must differ from /fog/start\n");
}

TEST(EngineUniforms, DocsListEveryNameOfTheTable) {
  const std::string docs = readFileOrEmpty(std::string(sourceDir()) + "/docs/UNITY.md");
  ASSERT_NE(docs.find("## Engine-set uniforms"), std::string::npos);
  for (const runtime::EngineUniform& u : runtime::engineUniformTable())
    EXPECT_NE(docs.find("| `" + std::string(u.name) + "` | " + u.meaning + " | " + u.value + " |"), std::string::npos)
        << u.name << " is not in docs/UNITY.md's table as the code has it";
  EXPECT_TRUE(runtime::isEngineUniform("unity_LightColor", {}));
  EXPECT_TRUE(runtime::isEngineUniform("_MainTex_TexelSize", {"_MainTex"}));
  EXPECT_FALSE(runtime::isEngineUniform("_Other_ST", {"_MainTex"}));
  EXPECT_FALSE(runtime::isEngineUniform("_X_ST", {}));
}

// Every value of the shader's 16 pixels, computed from the table's formulas.
std::vector<Vec4> expectedPixels(const scene::Scene& s) {
  const double t = s.time.seconds, dt = s.time.delta, w = s.width, h = s.height, n = s.camera.nearPlane,
               f = s.camera.farPlane;
  const double ln2 = std::log(2.0);
  const scene::Object& quad = s.objects[0];
  const Mat4 view = scene::inverse(scene::trs(s.camera.position, s.camera.rotation, {1, 1, 1}));
  const Mat4 mvp = scene::perspective(s.camera.fieldOfView, w / h, n, f) * view * quad.localToWorld();
  const Vec4 clip = mvp * Vec4{0.1, 0.2, 0.3, 1};
  const Vec4 eye = flipZ() * view * quad.localToWorld() * Vec4{0.1, 0.2, 0.3, 1};
  const double dielectric = 0.220916301;
  return {
      {t / 20 / 8, t / 8, 2 * t / 8, 3 * t / 8},
      {std::sin(t / 8) * 0.5 + 0.5, std::sin(t / 4) * 0.5 + 0.5, std::sin(t / 2) * 0.5 + 0.5, std::sin(t) * 0.5 + 0.5},
      {std::cos(t / 8) * 0.5 + 0.5, std::cos(t / 4) * 0.5 + 0.5, std::cos(t / 2) * 0.5 + 0.5, std::cos(t) * 0.5 + 0.5},
      {dt, 1 / dt / 40, dt, 1 / dt / 40},
      {w / 32, h / 2, (1 + 1 / w) / 2, (1 + 1 / h) / 4},
      {1 * 0.5 + 0.5, n, f / 40, 1 / f * 10},
      {(1 - f / n) / -80, (f / n) / 80, (1 - f / n) / f * -0.25, (f / n) / f * 0.25},
      {s.fog.color.x, s.fog.color.y, s.fog.color.z, s.fog.color.w},
      {s.fog.density / std::sqrt(ln2), s.fog.density / ln2, -1 / (s.fog.end - s.fog.start) * -4,
       s.fog.end / (s.fog.end - s.fog.start) * 0.5},
      {1, 1, 1, 1},
      {1, 1, 1, 1},
      {clip.x / clip.w * 0.5 + 0.5, clip.y / clip.w * 0.5 + 0.5, clip.z / clip.w * 0.5 + 0.5, clip.w / 20},
      {-eye.z / 20, eye.x * 0.1 + 0.5, eye.y * 0.1 + 0.5, 1},
      {1.0 / 3, 1.0 / 2, 3.0 / 4, 2.0 / 4},  // tests/fixtures/images/rgba8-3x2.png
      {dielectric, dielectric, dielectric, 1 - dielectric},
      {0.2, 0.4, 0.6, 1},  // the probe holds the flat ambient colour; a non-mirroring transform
  };
}

TEST(EngineUniforms, AShaderReadingThemRendersTheTablesValues) {
  const scene::Scene s = fixtureScene();
  const std::string out = (fs::temp_directory_path() / ("prism-engine-uniforms-" + std::to_string(getpid()) + ".png")).string();
  const auto r = runPrism({"render", kFixture, "-o", out, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, kWarning);
  const nlohmann::json stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["validationMessages"], nlohmann::json::array());
  EXPECT_EQ(stats["warnings"], nlohmann::json::array({kWarning.substr(kWarning.find("shader '"),
                                                                      kWarning.size() - kWarning.find("shader '") - 1)}));
  DiagnosticList d;
  const auto image = scene::loadPng(out, d);
  fs::remove(out);
  ASSERT_TRUE(image) << messages(d);
  ASSERT_EQ(image->width, 16);
  const std::vector<Vec4> expected = expectedPixels(s);
  for (int x = 0; x < 16; ++x) {
    const float* p = &image->pixels[static_cast<size_t>(x) * 4];
    const Vec4 e = expected[x];
    const double channels[4] = {e.x, e.y, e.z, e.w};
    for (int c = 0; c < 4; ++c) {
      ASSERT_GE(channels[c], 0) << "pixel " << x << " channel " << c << ": the encoding leaves [0, 1]";
      ASSERT_LE(channels[c], 1) << "pixel " << x << " channel " << c << ": the encoding leaves [0, 1]";
      EXPECT_NEAR(p[c], channels[c], 1.0 / 255) << "pixel " << x << " channel " << c;
    }
  }

  // --stats lists the warning too.
  const auto text = runPrism({"render", kFixture, "-o", out, "--stats"});
  fs::remove(out);
  EXPECT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("warning: shader 'Tests/Render/Engine Uniforms' reads uniform '_NotSetByAnyone'"),
            std::string::npos)
      << text.out;
}

TEST(EngineUniforms, AnUnknownUniformIsOneWarningPerShaderAsData) {
  scene::Scene s = fixtureScene();
  scene::Object second = s.objects[0];
  second.material.numbers["_Other"] = {1};  // another material: not batched with the first
  second.position = {-1, 0, 2};
  s.objects.push_back(second);
  CompileOptions options;
  options.includes.shaderlibDir = std::string(sourceDir()) + "/shaderlib";
  options.cacheDirectory = std::nullopt;
  tools::CompilingShaderProvider compiler(options);
  runtime::ShaderCache shaders({{}, std::nullopt, &compiler});
  DiagnosticList d;
  const auto meshes = runtime::loadSceneMeshes(s, d);
  ASSERT_TRUE(meshes) << messages(d);
  const auto plan = runtime::planFrame(s, meshes->infos, shaders, {}, d);
  ASSERT_TRUE(plan) << messages(d);
  EXPECT_EQ(plan->draws.size(), 2u);
  ASSERT_EQ(plan->uniformWarnings.size(), 1u);
  EXPECT_EQ(plan->uniformWarnings[0].file, s.objects[0].material.shader);
  EXPECT_EQ(plan->uniformWarnings[0].message,
            "shader 'Tests/Render/Engine Uniforms' reads uniform '_NotSetByAnyone', which is neither a material "
            "property nor set by the engine (docs/UNITY.md): it stays 0");
  // Each draw got its own object's transforms, and the frame's values.
  for (const runtime::PlannedDraw& draw : plan->draws) {
    const Mat4 world = s.objects[draw.objects[0]].localToWorld();
    expectNear(draw.matrices.at("glstate_matrix_mvp"), plan->projection * plan->view * world);
    expectNear(draw.values.at("_Time"), {0.1, 2, 4, 6});
  }
}

TEST(ValidationLayer, AVertexOutputNoFragmentStageReadsIsDroppedAndWarnsOfNothing) {
  const std::string out = (fs::temp_directory_path() / ("prism-unconsumed-" + std::to_string(getpid()) + ".png")).string();
  const auto r = runPrism({"render", "tests/fixtures/render/unconsumed-vertex-output.scene.json", "-o", out, "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  fs::remove(out);
  EXPECT_EQ(r.err, "");
  const nlohmann::json stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["validationMessages"], nlohmann::json::array());
  EXPECT_EQ(stats["warnings"], nlohmann::json::array());
}

// A manifest Prism's linker does not write (another tool's, or one edited by
// hand) may pair a vertex stage with a fragment stage that ignores one of its
// outputs: the layer's performance warning is a warning in the statistics.
TEST(ValidationLayer, APerformanceWarningIsAWarningListedInTheStatistics) {
  const fs::path dir = fs::temp_directory_path() / ("prism-unconsumed-" + std::to_string(getpid()));
  fs::remove_all(dir);
  for (const char* shader : {"unconsumed", "consumed"}) {
    const auto c = runPrism({"compile", "--no-cache", std::string("tests/fixtures/render/") + shader + "-vertex-output.shader",
                             "-o", dir.string()});
    ASSERT_EQ(c.exitCode, 0) << c.err;
  }
  const fs::path manifestPath = dir / "unconsumed-vertex-output.manifest.json";
  nlohmann::json manifest = nlohmann::json::parse(readFileOrEmpty(manifestPath.string()));
  const nlohmann::json consumed = nlohmann::json::parse(readFileOrEmpty((dir / "consumed-vertex-output.manifest.json").string()));
  const std::string vertex = consumed["passes"][0]["variants"][0]["vertex"];
  manifest["passes"][0]["variants"][0]["vertex"] = vertex;
  manifest["blobs"][vertex] = consumed["blobs"][vertex];
  std::ofstream(manifestPath) << manifest.dump(2);
  fs::remove(dir / "consumed-vertex-output.manifest.json");
  std::ofstream(dir / "scene.json")
      << R"({"image": {"width": 32, "height": 32}, "camera": {"position": [0, 0, -3]},
            "objects": [{"mesh": "sphere", "material": {"shader": "unconsumed-vertex-output.shader"}}]})";
  const std::string out = (dir / "out.png").string();
  const auto r = runPrism({"render", (dir / "scene.json").string(), "--manifest", dir.string(), "-o", out, "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_EQ(r.err.rfind((dir / "scene.json").string() + ": warning: Vulkan validation: warning: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("UNASSIGNED-CoreValidation-Shader-OutputNotConsumed"), std::string::npos) << r.err;
  const nlohmann::json stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["validationMessages"], nlohmann::json::array());
  ASSERT_EQ(stats["warnings"].size(), 1u);
  EXPECT_NE(stats["warnings"][0].get<std::string>().find("OutputNotConsumed"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ValidationLayer, AnErrorStillFailsTheRender) {
  const std::string out = (fs::temp_directory_path() / ("prism-validation-error-" + std::to_string(getpid()) + ".png")).string();
  const auto r = runPrism({"render", "tests/fixtures/render/validation-error.scene.json", "-o", out, "--json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_FALSE(fs::exists(out));
  const nlohmann::json failed = nlohmann::json::parse(r.out);
  EXPECT_EQ(failed["succeeded"], false);
  ASSERT_FALSE(failed["diagnostics"].empty());
  EXPECT_EQ(failed["diagnostics"][0]["severity"], "error");
  EXPECT_EQ(r.err.rfind("tests/fixtures/render/validation-error.scene.json: error: Vulkan validation: error: ", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find("requires SINT component type"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace prism::test
