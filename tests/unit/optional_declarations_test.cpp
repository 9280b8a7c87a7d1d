// compiler/optional_declarations.h on preprocessed text: what is kept, what is
// blanked, and that lines never move.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "prism/compiler/optional_declarations.h"

namespace prism {
namespace {

size_t lines(const std::string& text) { return static_cast<size_t>(std::count(text.begin(), text.end(), '\n')); }

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

const std::string kLibrary =
    "float4 unity_MatrixVP;\n"
    "#pragma prism_optional_begin\n"
    "float4 _Time;\n"
    "float4 _SinTime;\n"
    "float4 unity_LightPosition[8];\n"
    "samplerCUBE unity_SpecCube0;\n"
    "float Linear01Depth (float z) {\n"
    "\treturn 1.0 / (_ZBufferParams.x * z + 2.0e-3);\n"
    "}\n"
    "float4 _ZBufferParams;\n"
    "float4 Unused (float4 x) { return x * _SinTime; }\n"
    "struct Helper { float4 a; float b[2]; };\n"
    "#pragma prism_optional_end\n";

TEST(OptionalDeclarations, KeepsWhatTheCodeOutsideReachesTransitively) {
  const std::string text = kLibrary + "float4 frag () : SV_Target { return _Time + Linear01Depth(0.5); }\n";
  const std::string out = dropUnreachedOptionalDeclarations(text, "frag");
  EXPECT_TRUE(has(out, "float4 _Time;"));
  EXPECT_TRUE(has(out, "float Linear01Depth (float z) {"));
  EXPECT_TRUE(has(out, "float4 _ZBufferParams;"));  // reached through Linear01Depth, declared after it
  EXPECT_TRUE(has(out, "float4 unity_MatrixVP;"));   // not optional
  EXPECT_FALSE(has(out, "_SinTime"));                // only the unreached Unused reads it
  EXPECT_FALSE(has(out, "Unused"));
  EXPECT_FALSE(has(out, "unity_LightPosition"));
  EXPECT_FALSE(has(out, "unity_SpecCube0"));
  EXPECT_FALSE(has(out, "Helper"));
  EXPECT_FALSE(has(out, "prism_optional"));  // the markers go too
  EXPECT_EQ(lines(out), lines(text));
  EXPECT_EQ(out.size(), text.size());
}

TEST(OptionalDeclarations, TheEntryPointIsARoot) {
  const std::string text = kLibrary + "float4 other () : SV_Target { return 0; }\n";
  const std::string out = dropUnreachedOptionalDeclarations(text, "Unused");
  EXPECT_TRUE(has(out, "float4 Unused (float4 x)"));
  EXPECT_TRUE(has(out, "float4 _SinTime;"));
  EXPECT_FALSE(has(out, "float4 _Time;"));
}

TEST(OptionalDeclarations, AStructOrArrayIsKeptByItsName) {
  const std::string text = kLibrary + "Helper h () { Helper x; x.a = unity_LightPosition[2]; return x; }\n";
  const std::string out = dropUnreachedOptionalDeclarations(text, "h");
  EXPECT_TRUE(has(out, "struct Helper { float4 a; float b[2]; };"));
  EXPECT_TRUE(has(out, "float4 unity_LightPosition[8];"));
}

TEST(OptionalDeclarations, DirectivesInsideABlankedItemStay) {
  const std::string text =
      "#pragma prism_optional_begin\n"
      "float Gone (float x) {\n"
      "#line 40 \"other.cginc\"\n"
      "\treturn x;\n"
      "}\n"
      "#pragma prism_optional_end\n"
      "float4 frag () : SV_Target { return 1; }\n";
  const std::string out = dropUnreachedOptionalDeclarations(text, "frag");
  EXPECT_FALSE(has(out, "Gone"));
  EXPECT_TRUE(has(out, "#line 40 \"other.cginc\"\n"));
  EXPECT_EQ(lines(out), lines(text));
}

TEST(OptionalDeclarations, TextWithoutMarkersOrWithUnbalancedBracesIsUnchanged) {
  const std::string plain = "float4 _Time;\nfloat4 frag () : SV_Target { return 1; }\n";
  EXPECT_EQ(dropUnreachedOptionalDeclarations(plain, "frag"), plain);
  const std::string broken = kLibrary + "float4 frag () : SV_Target { return 1;\n";
  EXPECT_EQ(dropUnreachedOptionalDeclarations(broken, "frag"), broken);
  const std::string unclosed = "#pragma prism_optional_begin\nfloat4 _Time;\n";
  EXPECT_EQ(dropUnreachedOptionalDeclarations(unclosed, "frag"), unclosed);
}

}  // namespace
}  // namespace prism
