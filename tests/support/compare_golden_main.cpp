// prism_compare_golden ACTUAL.png GOLDEN.png: the render tests' golden image
// rule for tests written as scripts. Exit status 0 when they match, 1 when
// not (with the statistics on stderr), 2 for bad usage.

#include <iostream>

#include "golden_image.h"
#include "prism/scene/png.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: prism_compare_golden ACTUAL.png GOLDEN.png\n";
    return 2;
  }
  prism::DiagnosticList diagnostics;
  auto actual = prism::scene::loadPng(argv[1], diagnostics);
  auto golden = prism::scene::loadPng(argv[2], diagnostics);
  for (const prism::Diagnostic& d : diagnostics) std::cerr << prism::formatDiagnostic(d) << '\n';
  if (!actual || !golden) return 1;
  const prism::test::GoldenMatch match = prism::test::matchGoldenImage(*actual, *golden);
  std::cerr << argv[1] << ": " << (match.matches ? "matches " : "does not match ") << argv[2] << ": " << match.summary
            << '\n';
  return match.matches ? 0 : 1;
}
