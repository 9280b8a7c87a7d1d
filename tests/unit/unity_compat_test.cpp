// What glslang 12.0 (Debian 12's) lacks and Unity's compilers accept, as
// Prism supplies it (docs/UNITY.md, "What glslang 12.0 lacks"): a byte-order
// mark in any file, l-value swizzles of 1-component vectors, DX9-style writes
// to uniform globals, D3D's cbuffer packing (relaxed block layout) and
// AlphaToMask. Fixtures in tests/fixtures/unity-compat/.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "prism/compiler/compile_pipeline.h"
#include "prism/compiler/pipeline/glslang_compat.h"
#include "prism/runtime/renderer.h"
#include "prism/scene/scene.h"
#include "prism/tools/compiling_shader_provider.h"
#include "run_command.h"

namespace prism {
namespace {

const std::string kFixtures = "tests/fixtures/unity-compat/";

std::string source(const std::string& relative) { return std::string(test::sourceDir()) + "/" + relative; }

CompileOptions options() {
  CompileOptions o;
  o.includes.shaderlibDir = source("shaderlib");
  o.cacheDirectory = std::nullopt;
  o.jobs = 2;
  return o;
}

// Diagnostics as the CLI prints them, paths relative to the source tree.
std::vector<std::string> messages(const DiagnosticList& diagnostics) {
  std::vector<std::string> out;
  const std::string prefix = std::string(test::sourceDir()) + "/";
  for (const Diagnostic& d : diagnostics) {
    std::string text = formatDiagnostic(d);
    for (size_t at; (at = text.find(prefix)) != std::string::npos;) text.erase(at, prefix.size());
    out.push_back(text);
  }
  return out;
}

std::optional<CompiledShader> compileFixture(const std::string& name, DiagnosticList& diagnostics) {
  return compileShader(source(kFixtures + name), options(), diagnostics);
}

// The fixture fails to compile with exactly these messages, paths relative to the fixtures.
void expectCompileErrors(const std::string& name, const std::vector<std::string>& expected) {
  DiagnosticList diagnostics;
  EXPECT_FALSE(compileFixture(name, diagnostics)) << name;
  std::vector<std::string> relative;
  for (const std::string& message : messages(diagnostics))
    relative.push_back(message.rfind(kFixtures, 0) == 0 ? message.substr(kFixtures.size()) : message);
  EXPECT_EQ(relative, expected) << name;
}

std::optional<runtime::RenderResult> renderFixture(const std::string& sceneName, DiagnosticList& diagnostics) {
  tools::CompilingShaderProvider compiler(options());
  runtime::RendererOptions setup;
  setup.shaders.provider = &compiler;
  auto scene = scene::loadScene(source(kFixtures + sceneName), diagnostics);
  if (!scene) return std::nullopt;
  runtime::RenderOptions render;
  render.floatTarget = true;
  return runtime::renderScene(*scene, setup, render, diagnostics);
}

// ---- A UTF-8 byte-order mark -------------------------------------------------

TEST(UnityCompat, AByteOrderMarkMayStartTheShaderAndItsIncludes) {
  DiagnosticList diagnostics;
  EXPECT_TRUE(compileFixture("byte-order-mark.shader", diagnostics)) << testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(messages(diagnostics), std::vector<std::string>{});
}

TEST(UnityCompat, ColumnsOnTheFirstLineCountFromAfterTheByteOrderMark) {
  expectCompileErrors("byte-order-mark-error.shader",
                      {"byte-order-mark-error.cginc:1:29: error: 'undefinedBomColor': unknown variable",
                       // glslang's 'return' type mismatch on the same line is a cascade, not shown
                       "byte-order-mark-error.shader:4:4: note: in the vertex stage of pass #0, variant <no keywords "
                       "defined>"});
}

// ---- 1-component vectors ------------------------------------------------------

TEST(UnityCompat, OneComponentVectorsAreScalarsBeforeEveryProgram) {
  EXPECT_EQ(pipeline::glslangCompatPreamble(),
            "#define float1 float\n#define half1 half\n#define double1 double\n#define int1 int\n"
            "#define uint1 uint\n#define bool1 bool\n#define min16float1 min16float\n"
            "#define min10float1 min10float\n#define min16int1 min16int\n#define min12int1 min12int\n"
            "#define min16uint1 min16uint\n");
}

TEST(UnityCompat, OneComponentVectorsTakeSwizzlesOnTheLeftOfAnAssignment) {
  DiagnosticList diagnostics;
  auto compiled = compileFixture("one-component-vectors.shader", diagnostics);
  ASSERT_TRUE(compiled) << testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(messages(diagnostics), std::vector<std::string>{});
  // The interpolators are scalars on both sides of the interface.
  const manifest::Variant& variant = compiled->manifest.passes[0].variants[0];
  const StageReflection& vertex = compiled->manifest.blobs.at(variant.vertexBlob).reflection;
  ASSERT_EQ(vertex.outputs.size(), 2u);
  EXPECT_EQ(vertex.outputs[0].semantic, "TEXCOORD0");
  EXPECT_EQ(vertex.outputs[0].type, "float");
  EXPECT_EQ(vertex.outputs[1].type, "float");
}

// ---- Separate textures and samplers ---------------------------------------------

TEST(UnityCompat, ATextureAndItsSamplerStateBecomeOneCombinedSampler) {
  DiagnosticList diagnostics;
  auto compiled = compileFixture("separate-texture-sampler.shader", diagnostics);
  ASSERT_TRUE(compiled) << testing::PrintToString(messages(diagnostics));
  const manifest::Variant& variant = compiled->manifest.passes[0].variants[0];
  const StageReflection& fragment = compiled->manifest.blobs.at(variant.fragmentBlob).reflection;
  ASSERT_EQ(fragment.textures.size(), 1u);
  EXPECT_EQ(fragment.textures[0].name, "_MainTex");
  EXPECT_EQ(fragment.textures[0].dimension, "2D");
}

// A StructuredBuffer is reflected as a storage buffer, element layout
// included (a storage image, which the renderer cannot bind, is an error:
// tests/golden/resource_kinds_test.cpp).
TEST(UnityCompat, AStructuredBufferIsReflectedAsAStorageBuffer) {
  DiagnosticList diagnostics;
  const auto compiled = compileFixture("storage-buffer.shader", diagnostics);
  ASSERT_TRUE(compiled) << testing::PrintToString(messages(diagnostics));
  const manifest::Variant& variant = compiled->manifest.passes[0].variants[0];
  const StageReflection& fragment = compiled->manifest.blobs.at(variant.fragmentBlob).reflection;
  ASSERT_EQ(fragment.storageBuffers.size(), 1u);
  const StorageBuffer& colors = fragment.storageBuffers[0];
  EXPECT_EQ(colors.name, "_Colors");
  EXPECT_TRUE(colors.readOnly);
  ASSERT_EQ(colors.members.size(), 1u);
  EXPECT_EQ(colors.members[0].type, "vec4");
  EXPECT_EQ(colors.members[0].arraySizes, std::vector<uint32_t>{0});
  EXPECT_EQ(colors.members[0].arrayStride, 16u);
}

// ---- Writes to uniform globals ----------------------------------------------------

TEST(PrivatizeAssignedUniforms, WrittenUniformGlobalsGetAPrivateCopyOnTheDeclarationsLine) {
  const std::string in =
      "#line 1 \"a.shader\"\n"
      "uniform float4 _Color; float _Boost, _Steps[2] : register(c3);\n"
      "static float _Static; const float _Const = 1; sampler2D _MainTex; Texture2D _T;\n"
      "struct S { float _Boost; }; cbuffer B { float _InBlock; };\n"
      "float4 f(float4 c) { _Boost = saturate(_Boost); _Steps[1] += 1; return c; }\n"
      "float4 g(S s) { s._Boost = 2; if (_Color.x == 1) return _Color; _Color.rgb *= 2; ++_Static;\n"
      "  return _Color * _Boost; }\n";
  EXPECT_EQ(pipeline::privatizeAssignedUniforms(in),
            "#line 1 \"a.shader\"\n"
            "uniform float4 _Color; static float4 _Color_prism_private = _Color; float _Boost, _Steps[2] : "
            "register(c3); static float _Boost_prism_private = _Boost; static float _Steps_prism_private[2] = _Steps;\n"
            "static float _Static; const float _Const = 1; sampler2D _MainTex; Texture2D _T;\n"
            "struct S { float _Boost; }; cbuffer B { float _InBlock; };\n"
            "float4 f(float4 c) { _Boost_prism_private = saturate(_Boost_prism_private); _Steps_prism_private[1] += 1; "
            "return c; }\n"
            "float4 g(S s) { s._Boost = 2; if (_Color_prism_private.x == 1) return _Color_prism_private; "
            "_Color_prism_private.rgb *= 2; ++_Static;\n"
            "  return _Color_prism_private * _Boost_prism_private; }\n");
}

TEST(PrivatizeAssignedUniforms, TextThatOnlyReadsItsUniformsIsUnchanged) {
  const std::string reads = "float u; float4 v : register(c1);\nfloat4 f(float x) { return u == x ? v : -v * u; }\n";
  EXPECT_EQ(pipeline::privatizeAssignedUniforms(reads), reads);
  // A copy's name the program already uses is left to glslang's error.
  const std::string taken = "float u; float u_prism_private;\nvoid f() { u = 1; }\n";
  EXPECT_EQ(pipeline::privatizeAssignedUniforms(taken), taken);
}

TEST(PrivatizeAssignedUniforms, ScalarVectorAndMatrixGlobalsGetACopyAndOtherTypesDoNot) {
  const std::string in =
      "float4x4 _M; min16float3 _H; float5 _Bad; int2x3 _I; float4x _Half;\n"
      "void f() { _M = 0; _H = 1; _Bad = 2; _I = 3; _Half = 4; }\n";
  EXPECT_EQ(pipeline::privatizeAssignedUniforms(in),
            "float4x4 _M; static float4x4 _M_prism_private = _M; min16float3 _H; static min16float3 _H_prism_private = "
            "_H; float5 _Bad; int2x3 _I; static int2x3 _I_prism_private = _I; float4x _Half;\n"
            "void f() { _M_prism_private = 0; _H_prism_private = 1; _Bad = 2; _I_prism_private = 3; _Half = 4; }\n");
}

// ---- Unity's pragmas in preprocessed text -----------------------------------------

TEST(BlankUnityPragmas, OnlyTheLinesOfPragmasUnityConsumesAreEmptied) {
  EXPECT_EQ(pipeline::blankUnityPragmas("#pragma vertex vert\n"
                                        "float x; #pragma fragment frag\n"
                                        "  \t#pragma target 3.0\n"
                                        "#pragma warning(disable : 3571)\n"
                                        "#pragma multi_compile_fwdadd\n"
                                        "#pragma surface surf Lambert"),
            "\n"
            "float x; #pragma fragment frag\n"
            "\n"
            "#pragma warning(disable : 3571)\n"
            "\n");
}

TEST(UnityCompat, AUniformAFunctionWritesStillReceivesTheMaterialsValue) {
  DiagnosticList diagnostics;
  auto compiled = compileFixture("uniform-write.shader", diagnostics);
  ASSERT_TRUE(compiled) << testing::PrintToString(messages(diagnostics));
  // Reflection names the uniform (the runtime fills it), never the private copy.
  const manifest::Variant& variant = compiled->manifest.passes[0].variants[0];
  const StageReflection& fragment = compiled->manifest.blobs.at(variant.fragmentBlob).reflection;
  std::vector<std::string> members;
  for (const UniformBuffer& buffer : fragment.uniformBuffers)
    for (const BufferMember& member : buffer.members) members.push_back(buffer.name + "." + member.name);
  EXPECT_NE(std::find(members.begin(), members.end(), "$Global._Boost"), members.end()) << testing::PrintToString(members);
  EXPECT_NE(std::find(members.begin(), members.end(), "$Global._Steps"), members.end());
  for (const std::string& member : members) EXPECT_EQ(member.find("prism_private"), std::string::npos) << member;
  // D3D packing: in cbuffer Packed, the float3 follows the float at offset 4.
  for (const UniformBuffer& buffer : fragment.uniformBuffers)
    for (const BufferMember& member : buffer.members) {
      if (member.name == "_Packed") {
        EXPECT_EQ(member.offset, 4u);
      }
    }

  // Drawn: saturate(0.3 * 2) + _Pad 0.125 + (_Steps[1] 0 + 0.25), then _Packed.yz.
  auto frame = renderFixture("uniform-write.scene.json", diagnostics);
  ASSERT_TRUE(frame) << testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(frame->validationMessages, std::vector<std::string>{});
  const scene::Vec4 centre = frame->image.at(8, 8);
  EXPECT_NEAR(centre.x, 0.975, 1e-6);
  EXPECT_NEAR(centre.y, 0.5, 1e-6);
  EXPECT_NEAR(centre.z, 0.75, 1e-6);
}

TEST(UnityCompat, AMistakeWithAWrittenUniformNamesTheUniform) {
  expectCompileErrors("uniform-write-error.shader",
                      {"uniform-write-error.shader:13:12: error: '_Boost': can't use function syntax on variable",
                       "uniform-write-error.shader:6:4: note: in the fragment stage of pass #0, variant <no keywords "
                       "defined>"});
}

// ---- AlphaToMask ------------------------------------------------------------------

// Vulkan leaves the coverage of alphas between 0 and 1 to the implementation;
// alpha 0 covers no sample and alpha 1 all of them.
TEST(UnityCompat, AlphaToMaskDropsWhatAlphaDoesNotCover) {
  DiagnosticList diagnostics;
  auto frame = renderFixture("alpha-to-mask.scene.json", diagnostics);
  ASSERT_TRUE(frame) << testing::PrintToString(messages(diagnostics));
  EXPECT_EQ(frame->validationMessages, std::vector<std::string>{});
  EXPECT_EQ(frame->stats.pipelinesBound, 2u);  // AlphaToMask [_AlphaToMask] is part of the pipeline key
  const auto red = [&](int x, int y) { return frame->image.at(x, y).x; };
  EXPECT_EQ(red(8, 8), 0.0) << "masked, alpha 0: the background";
  EXPECT_EQ(red(24, 8), 1.0) << "masked, alpha 1";
  EXPECT_EQ(red(8, 24), 1.0) << "not masked, alpha 0";
  EXPECT_EQ(red(24, 24), 1.0) << "not masked, alpha 1";
}

}  // namespace
}  // namespace prism
