// prism's diagnostics as people read them (cli/diagnostics_output): the
// source line and a caret under the column, one note naming stage, pass and
// variant, colour only where asked or on a terminal, glslc's -Werror, -w, -q
// and -v, and compile's one progress line on a terminal.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "diagnostics_output.h"
#include "run_command.h"

using prism::test::runPrism;
using prism::test::runPrismOnTerminal;

namespace {

const std::string kFixtures = "tests/fixtures/compile/";

std::string outputDir() {
  return (std::filesystem::temp_directory_path() / ("prism-diagnostics-" + std::to_string(getpid()))).string();
}

TEST(DiagnosticsOutput, AnErrorInFragIsInTheFragmentStageWithItsSourceLineAndCaret) {
  const auto r = runPrism({"compile", "--no-cache", kFixtures + "error-in-fragment.shader", "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 1);
  // glslang's cascade on the same statement ("cannot convert from ' temp void'") is not shown.
  EXPECT_EQ(r.err,
            kFixtures + "error-in-fragment.shader:9:21: error: 'undefinedAlbedo': unknown variable\n"
            "   9 | \t\t\t\tfloat3 albedo = undefinedAlbedo;\n"
            "     | \t\t\t\t                ^~~~~~~~~~~~~~~\n" +
            kFixtures + "error-in-fragment.shader:4:4: note: in the fragment stage of pass #0, variant <no keywords defined>\n"
            "   4 | \t\t\tCGPROGRAM\n"
            "     | \t\t\t^~~~~~~~~\n");
}

TEST(DiagnosticsOutput, AMissingIncludeInAGuardedFileIsTheFirstAndOnlyError) {
  const auto r = runPrism({"compile", "--no-cache", kFixtures + "guarded-missing-include.shader", "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.find("missing #endif"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind(kFixtures + "sub/guarded.cginc:3:1: error: cannot find include 'not-there.cginc' (searched ", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find("\n   3 | #include \"not-there.cginc\"\n     | ^~~~~~~~\n"), std::string::npos) << r.err;
}

// `^~~~` spans the token at the column: a pragma argument to the next blank,
// a number with its sign, fraction and exponent, a string, an identifier.
TEST(DiagnosticsOutput, TheCaretSpansTheTokenAtTheColumn) {
  const std::string file = outputDir() + "-tokens.shader";
  prism::test::writeFile(file, "#pragma multi_compile _ BAD-DASH FOO=1\n  _Gloss (\"Gloss\", Range(-1.5e3, 2)) = 0.5\n");
  prism::DiagnosticList diagnostics;
  struct Case {
    int line, column;
    size_t length;  // of the token there
  };
  const Case cases[] = {{1, 25, 8}, {1, 34, 5}, {2, 26, 6}, {2, 11, 7}, {2, 3, 6}, {1, 1, 7}};
  for (const Case& c : cases) diagnostics.error({file, c.line, c.column}, "here");
  std::ostringstream out;
  prism::cli::writeDiagnostics(out, diagnostics, {});
  const std::string lines[] = {"#pragma multi_compile _ BAD-DASH FOO=1", "  _Gloss (\"Gloss\", Range(-1.5e3, 2)) = 0.5"};
  std::string expected;
  for (const Case& c : cases)
    expected += file + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": error: here\n   " +
                std::to_string(c.line) + " | " + lines[c.line - 1] + "\n     | " + std::string(c.column - 1, ' ') + "^" +
                std::string(c.length - 1, '~') + "\n";
  EXPECT_EQ(out.str(), expected);
  std::filesystem::remove(file);
}

TEST(DiagnosticsOutput, HlslWarningsAreShownAndFollowWAndWerror) {
  const std::string shader = kFixtures + "hlsl-warning.shader";
  const std::string warning = kFixtures + "hlsl-warning.shader:10:6: warning: 'unknownattr': unrecognized attribute\n"
                              "  10 | \t\t\t\t[unknownattr] for (int i = 0; i < 4; ++i) s += i;\n"
                              "     | \t\t\t\t ^~~~~~~~~~~\n";
  auto r = runPrism({"compile", "--no-cache", shader, "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.err, warning);
  r = runPrism({"compile", "--no-cache", "-w", shader, "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.err, "");
  // -Werror fails the build before it writes anything, as an error does.
  std::filesystem::remove_all(outputDir());
  r = runPrism({"compile", "--no-cache", "-Werror", shader, "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 1);
  std::string asError = warning;
  asError.replace(asError.find("warning:"), 8, "error:");
  EXPECT_EQ(r.err, asError);
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(std::filesystem::exists(outputDir() + "/hlsl-warning.manifest.json"));
  EXPECT_FALSE(std::filesystem::exists(outputDir() + "/blobs"));
  std::filesystem::remove_all(outputDir());
}

// A build with nothing to do shows the warnings its last compile gave (the
// build stamp keeps them), so -Werror fails it as it would a full build.
TEST(DiagnosticsOutput, AnUpToDateBuildShowsItsWarningsAgainAndWerrorFailsIt) {
  const std::string cache = outputDir() + "-cache";
  const std::string shader = kFixtures + "hlsl-warning.shader";
  const std::string manifest = outputDir() + "/hlsl-warning.manifest.json";
  const auto first = runPrism({"compile", "--cache", cache, shader, "-o", outputDir()});
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_NE(first.err.find("warning: 'unknownattr'"), std::string::npos) << first.err;
  const auto again = runPrism({"compile", "--cache", cache, shader, "-o", outputDir()});
  EXPECT_EQ(again.exitCode, 0);
  EXPECT_EQ(again.out, shader + ": up to date -> " + manifest + "\n");
  EXPECT_EQ(again.err, first.err);
  const std::string before = prism::test::readFileOrEmpty(manifest);
  const auto strict = runPrism({"compile", "--cache", cache, "-Werror", shader, "-o", outputDir()});
  EXPECT_EQ(strict.exitCode, 1);
  std::string asError = first.err;
  asError.replace(asError.find("warning:"), 8, "error:");
  EXPECT_EQ(strict.err, asError);
  EXPECT_EQ(strict.out, "");
  EXPECT_EQ(prism::test::readFileOrEmpty(manifest), before);
  // Into a new folder, from the build record (which keeps the warnings too): still nothing written.
  const auto cached = runPrism({"compile", "--cache", cache, "-Werror", shader, "-o", outputDir() + "/new"});
  EXPECT_EQ(cached.exitCode, 1);
  EXPECT_EQ(cached.err, asError);
  EXPECT_FALSE(std::filesystem::exists(outputDir() + "/new/hlsl-warning.manifest.json"));
  std::filesystem::remove_all(cache);
  std::filesystem::remove_all(outputDir());
}

TEST(DiagnosticsOutput, WarningsOfCachedProgramsAreShownAgain) {
  const std::string cache = outputDir() + "-cache";
  const std::string shader = kFixtures + "hlsl-warning.shader";
  const auto first = runPrism({"compile", "--cache", cache, shader, "-o", outputDir() + "/a"});
  // From the cache's programs (the build records removed), then from the record the build wrote.
  std::filesystem::remove_all(cache + "/records");
  const auto second = runPrism({"compile", "--cache", cache, shader, "-o", outputDir() + "/b"});
  EXPECT_NE(second.out.find("from cache"), std::string::npos) << second.out;
  EXPECT_EQ(second.err, first.err);
  EXPECT_NE(second.err.find("warning: 'unknownattr'"), std::string::npos);
  const auto third = runPrism({"compile", "--cache", cache, shader, "-o", outputDir() + "/c"});
  EXPECT_NE(third.out.find("from the cache's build record"), std::string::npos) << third.out;
  EXPECT_EQ(third.err, first.err);
  std::filesystem::remove_all(cache);
  std::filesystem::remove_all(outputDir());
}

TEST(DiagnosticsOutput, QuietPrintsOnlyDiagnosticsAndVerboseTheDetails) {
  const std::string tutorial = "examples/tutorial/My First Lighting Shader.shader";
  auto r = runPrism({"compile", "--no-cache", "-q", tutorial, "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  r = runPrism({"compile", "--no-cache", "-v", tutorial, "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.err.find(tutorial + ":41:4: note: pass #1 (LightMode ForwardAdd): its variants need 4 different "
                                  "descriptor layouts\n"),
            std::string::npos)
      << r.err;
  r = runPrism({"compile", "-q", "-v", tutorial, "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "prism compile: -q and -v contradict");
  std::filesystem::remove_all(outputDir());
}

TEST(DiagnosticsOutput, ColourWhenAskedOrOnATerminalUnlessNoColor) {
  const std::vector<std::string> args = {"variants", "tests/golden/shaderlab/38-empty.shader"};
  const std::string red = "\033[1;31merror: \033[0m";
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> all = args;
    all.insert(all.end(), more.begin(), more.end());
    return all;
  };
  // Piped: none by default or with --color=never; --color=always gives clang's codes.
  EXPECT_EQ(runPrism(args).err.find('\033'), std::string::npos);
  EXPECT_EQ(runPrism(with({"--color=never"})).err.find('\033'), std::string::npos);
  const auto always = runPrism(with({"--color=always"}));
  EXPECT_EQ(always.err,
            "\033[1mtests/golden/shaderlab/38-empty.shader:1:1: \033[0m" + red +
                "\033[1mempty file: expected 'Shader \"name\" { ... }'\033[0m\n");
  // On a terminal: colour, unless NO_COLOR is set (and not empty) or --color=never.
  EXPECT_NE(runPrismOnTerminal(args).out.find(red), std::string::npos);
  EXPECT_EQ(runPrismOnTerminal(args, {"NO_COLOR=1"}).out.find('\033'), std::string::npos);
  EXPECT_NE(runPrismOnTerminal(args, {"NO_COLOR="}).out.find(red), std::string::npos);
  EXPECT_EQ(runPrismOnTerminal(with({"--color=never"})).out.find('\033'), std::string::npos);
  EXPECT_NE(runPrismOnTerminal(with({"--color=always"}), {"NO_COLOR=1"}).out.find(red), std::string::npos);
  const auto bad = runPrism(with({"--color=sometimes"}));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_EQ(bad.err.substr(0, bad.err.find('\n')), "prism variants: --color is auto, always or never, got 'sometimes'");
}

TEST(DiagnosticsOutput, CompileShowsOneProgressLineForTheWholeJobOnATerminal) {
  const std::string a = "examples/tutorial/My First Lighting Shader.shader";
  const std::string b = kFixtures + "fragment-only-keyword.shader";
  const auto r = runPrismOnTerminal({"compile", "--no-cache", "-j2", a, b, "-o", outputDir()});
  EXPECT_EQ(r.exitCode, 0) << r.out;
  // Both shaders' programs are one job: one count over all of them.
  EXPECT_NE(r.out.find("\r2 shaders, programs 1/"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\r2 shaders, programs 2/"), std::string::npos) << r.out;
  // The first ETA waits for the first program on each of the two threads
  // (which builds glslang's tables), of the job.
  for (const char* early : {"programs 1/", "programs 2/"})
    for (size_t at = r.out.find(early); at != std::string::npos; at = r.out.find(early, at + 1)) {
      const std::string shown = r.out.substr(at, r.out.find('\r', at) - at);
      EXPECT_EQ(shown.find("ETA"), std::string::npos) << shown;
    }
  // Each line is erased before a result is printed, so no bar stays in the
  // scrollback: the text left after the last erase is the last result line.
  const size_t lastErase = r.out.rfind("\r\033[K");
  ASSERT_NE(lastErase, std::string::npos);
  EXPECT_EQ(r.out.find("shaders, programs ", lastErase), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fragment-only-keyword.shader: ", lastErase), std::string::npos) << r.out;
  // Piped, nothing of it.
  const auto piped = runPrism({"compile", "--no-cache", "-j2", a, b, "-o", outputDir()});
  EXPECT_EQ(piped.err, "");
  // -q: no progress on a terminal either.
  const auto quiet = runPrismOnTerminal({"compile", "--no-cache", "-q", a, "-o", outputDir()});
  EXPECT_EQ(quiet.out, "");
  std::filesystem::remove_all(outputDir());
}

}  // namespace
