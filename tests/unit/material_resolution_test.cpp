// Render state bound to material properties resolves through the
// render-state tables, in Unity's integer order.

#include <gtest/gtest.h>

#include "prism/runtime/material_resolution.h"

namespace prism::runtime {
namespace {

using namespace prism::manifest;

template <typename T>
StateValue<T> bound(const std::string& property) {
  StateValue<T> value;
  value.property = property;
  return value;
}

TEST(MaterialResolution, PropertyBoundStateTakesUnitysIntegers) {
  RenderState state;
  state.blend = BlendState{};
  state.blend->src = bound<BlendFactor>("_SrcBlend");
  state.blend->dst = bound<BlendFactor>("_DstBlend");
  state.blendOp = BlendOpState{bound<BlendOp>("_BlendOp"), std::nullopt};
  state.zWrite = bound<OnOff>("_ZWrite");
  state.zTest = bound<CompareFunction>("_ZTest");
  state.cull = bound<CullMode>("_Cull");
  state.colorMask = ColorMaskState{bound<ColorMask>("_ColorMask"), std::nullopt};
  ResolvedMaterial material;
  material.numbers = {{"_SrcBlend", {5}}, {"_DstBlend", {10}}, {"_BlendOp", {2}}, {"_ZWrite", {0}},
                      {"_ZTest", {0}},    {"_Cull", {1}},      {"_ColorMask", {ColorMask::kRed | ColorMask::kAlpha}}};
  const PipelineState s = resolveState(state, material);
  EXPECT_TRUE(s.blend.enabled);
  EXPECT_EQ(s.blend.src, BlendFactor::SrcAlpha);
  EXPECT_EQ(s.blend.dst, BlendFactor::OneMinusSrcAlpha);
  EXPECT_EQ(s.blend.srcAlpha, BlendFactor::SrcAlpha);  // no separate alpha factors: the colour ones
  EXPECT_EQ(s.blend.op, BlendOp::RevSub);
  EXPECT_EQ(s.blend.opAlpha, BlendOp::RevSub);
  EXPECT_FALSE(s.zWrite);
  EXPECT_EQ(s.zTest, CompareFunction::Disabled);
  EXPECT_EQ(s.cull, CullMode::Front);
  EXPECT_EQ(colorMaskName(s.colorMask), "RA");
}

TEST(MaterialResolution, AMissingOrUnknownNumberTakesTheDefault) {
  RenderState state;
  state.blend = BlendState{};
  state.blend->src = bound<BlendFactor>("_SrcBlend");
  state.blend->dst = bound<BlendFactor>("_Missing");
  state.cull = bound<CullMode>("_Cull");
  ResolvedMaterial material;
  material.numbers = {{"_SrcBlend", {11}}, {"_Cull", {-1}}};
  const PipelineState s = resolveState(state, material);
  EXPECT_FALSE(s.blend.enabled);  // One Zero
  EXPECT_EQ(s.cull, CullMode::Back);
  EXPECT_EQ(s.zTest, CompareFunction::LEqual);
  EXPECT_TRUE(s.zWrite);
}

}  // namespace
}  // namespace prism::runtime
