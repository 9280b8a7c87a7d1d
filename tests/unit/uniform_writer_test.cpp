// Uniform packing follows reflection: offsets, array strides, matrix layout.

#include <gtest/gtest.h>

#include <cstring>

#include "prism/runtime/uniform_writer.h"

namespace prism::runtime {
namespace {

float at(const std::vector<uint8_t>& bytes, size_t offset) {
  float f;
  std::memcpy(&f, &bytes[offset], 4);
  return f;
}

UniformBuffer layout() {
  UniformBuffer b;
  b.name = "$Global";
  b.size = 256;
  b.members = {{"_Color", "vec4", 0, 16, {}, 0, 0, false},
               {"_Position", "vec3", 16, 12, {}, 0, 0, false},
               {"_Scale", "float", 28, 4, {}, 0, 0, false},
               {"_Colors", "vec4", 32, 64, {4}, 16, 0, false},
               {"_HlslMatrix", "mat4", 96, 64, {}, 0, 16, true},
               {"_GlslMatrix", "mat4", 160, 64, {}, 0, 16, false},
               {"_Count", "int", 224, 4, {}, 0, 0, false}};
  return b;
}

TEST(UniformWriter, WritesByNameAtReflectedOffsets) {
  const UniformBuffer b = layout();
  UniformWriter w(b);
  EXPECT_TRUE(w.set("_Color", {0.1, 0.2, 0.3, 0.4}));
  EXPECT_TRUE(w.set("_Position", {1, 2, 3}));
  EXPECT_TRUE(w.set("_Scale", {7}));
  EXPECT_TRUE(w.set("_Colors", {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1}));  // three of four
  EXPECT_TRUE(w.set("_Count", {5}));
  EXPECT_FALSE(w.set("_Missing", {1}));
  const auto& bytes = w.bytes();
  EXPECT_FLOAT_EQ(at(bytes, 8), 0.3f);
  EXPECT_FLOAT_EQ(at(bytes, 20), 2);
  EXPECT_FLOAT_EQ(at(bytes, 28), 7);
  EXPECT_FLOAT_EQ(at(bytes, 32 + 16 + 4), 1);  // _Colors[1].g
  EXPECT_FLOAT_EQ(at(bytes, 32 + 48), 0);      // _Colors[3] untouched
  int32_t count;
  std::memcpy(&count, &bytes[224], 4);
  EXPECT_EQ(count, 5);
  EXPECT_EQ(w.unsetMembers(), (std::vector<std::string>{"_HlslMatrix", "_GlslMatrix"}));
}

TEST(UniformWriter, MatricesFollowTheMemberLayout) {
  const UniformBuffer b = layout();
  UniformWriter w(b);
  scene::Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.at(r, c) = 10 * r + c;  // element (row, column)
  EXPECT_TRUE(w.setMatrix("_HlslMatrix", m));
  EXPECT_TRUE(w.setMatrix("_GlslMatrix", m));
  EXPECT_FALSE(w.setMatrix("_Color", m));
  const auto& bytes = w.bytes();
  // HLSL globals (SPIR-V RowMajor): the mathematical columns are contiguous.
  EXPECT_FLOAT_EQ(at(bytes, 96 + 4), 10);   // column 0, row 1
  EXPECT_FLOAT_EQ(at(bytes, 96 + 16), 1);   // column 1, row 0
  // ColMajor members: rows contiguous.
  EXPECT_FLOAT_EQ(at(bytes, 160 + 4), 1);   // row 0, column 1
  EXPECT_FLOAT_EQ(at(bytes, 160 + 16), 10); // row 1, column 0
}

}  // namespace
}  // namespace prism::runtime
