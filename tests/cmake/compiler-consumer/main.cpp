// compile-shader FILE.shader: compiles a shader in memory with the installed
// shader library (PRISM_SHADERLIB_DIR, from the package) and prints its name
// and variant count per pass. Exit status 0 on success, 1 on errors.

#include <iostream>

#include "prism/tools/compiling_shader_provider.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: compile-shader FILE.shader\n";
    return 2;
  }
  prism::CompileOptions options;
  options.includes.shaderlibDir = PRISM_SHADERLIB_DIR;
  options.cacheDirectory = std::nullopt;
  prism::tools::CompilingShaderProvider compiler(options);
  prism::DiagnosticList diagnostics;
  auto shader = compiler.compiledShader(argv[1], prism::scene::ColorSpace::Gamma, diagnostics);
  for (const prism::Diagnostic& d : diagnostics) std::cerr << prism::formatDiagnostic(d) << '\n';
  if (!shader || diagnostics.hasErrors()) return 1;
  std::cout << shader->name;
  for (const prism::manifest::Pass& pass : shader->passes) std::cout << ' ' << pass.variants.size();
  std::cout << '\n';
  return 0;
}
