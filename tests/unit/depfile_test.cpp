// Dependency files: Make's escaping, and `prism compile --depfile` on a full
// build, on a no-op one (whose list comes from the stamp) and on one into a
// new folder (whose list comes from the build record).

#include <gtest/gtest.h>

#include "prism/compiler/depfile.h"
#include "run_command.h"
#include "temp_dir.h"

namespace prism::test {
namespace {

TEST(Depfile, PathsAreAbsoluteSortedAndEscaped) {
  EXPECT_EQ(makeDepfile("/out/My Shader.manifest.json", {"/src/b$x.cginc", "/src/a#1.cginc", "/src/x/../My Shader.shader"}),
            "/out/My\\ Shader.manifest.json: \\\n"
            "  /src/My\\ Shader.shader \\\n"
            "  /src/a\\#1.cginc \\\n"
            "  /src/b$$x.cginc\n");
  EXPECT_EQ(makeDepfile("/out/none.manifest.json", {}), "/out/none.manifest.json:\n");
  // GNU make splits a rule at an unescaped ':' (tests/cli/depfile_make_test.sh runs make on one).
  EXPECT_EQ(makeDepfile("/out/a:b.manifest.json", {"/src/c:d.cginc"}), "/out/a\\:b.manifest.json: \\\n  /src/c\\:d.cginc\n");
}

TEST(Depfile, CompileWritesEveryFileReadOnAFullAndANoOpBuild) {
  TempDir work;
  const std::string out = work.str() + "/out dir", cache = work.str() + "/cache";
  const std::string src = sourceDir();
  const std::string expected = work.str() + "/out\\ dir/includes.manifest.json: \\\n  " + src +
                               "/shaderlib/HLSLSupport.cginc \\\n  " + src + "/shaderlib/UnityCG.cginc \\\n  " + src +
                               "/shaderlib/UnityInstancing.cginc \\\n  " + src +
                               "/shaderlib/UnityShaderVariables.cginc \\\n  " + src +
                               "/tests/fixtures/compile/extra/from-include-dir.cginc \\\n  " + src +
                               "/tests/fixtures/compile/includes.shader \\\n  " + src +
                               "/tests/fixtures/compile/sub/nested.cginc \\\n  " + src +
                               "/tests/fixtures/compile/sub/relative.cginc\n";
  for (const char* build : {"full", "no-op"}) {
    const std::string depfile = work.str() + "/" + build + ".d";
    const auto r = runPrism({"compile", "tests/fixtures/compile/includes.shader", "-I", "tests/fixtures/compile/extra",
                             "-o", out, "--cache", cache, "--depfile", depfile});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.find("up to date") != std::string::npos, std::string(build) == "no-op") << r.out;
    EXPECT_EQ(readFileOrEmpty(depfile), expected) << build;
  }
  // Into a new folder, from the build record: the files it recorded.
  const std::string depfile = work.str() + "/record.d";
  const auto r = runPrism({"compile", "tests/fixtures/compile/includes.shader", "-I", "tests/fixtures/compile/extra",
                           "-o", work.str() + "/new dir", "--cache", cache, "--depfile", depfile});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("build record"), std::string::npos) << r.out;
  std::string fromRecord = expected;
  fromRecord.replace(fromRecord.find("/out\\ dir/"), 10, "/new\\ dir/");
  EXPECT_EQ(readFileOrEmpty(depfile), fromRecord);
}

TEST(Depfile, NeedsExactlyOneInput) {
  const std::string shader = "tests/fixtures/compile/includes.shader";
  const auto r = runPrism({"compile", shader, shader, "-o", "/tmp/x", "--depfile", "/tmp/x.d"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "prism compile: --depfile takes one input file");
}

}  // namespace
}  // namespace prism::test
