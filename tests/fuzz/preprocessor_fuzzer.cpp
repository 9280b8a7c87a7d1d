// libFuzzer target: any bytes as a shader through the pragma scanner (with
// its #if evaluation and #includes from the bundled shader library) and then
// glslang's preprocessor behind Prism's expansion bound, and Prism's passes
// over preprocessed text (optional declarations, uniform copies, Unity's
// pragmas) over both glslang's output and the raw program text, must give
// diagnostics, never a crash, a hang, runaway memory or a sanitizer report.
// Build with -DPRISM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; run scripts/fuzz.sh.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "prism/compiler/glslang_frontend.h"
#include "prism/compiler/macro_expansion_bound.h"
#include "prism/compiler/optional_declarations.h"
#include "prism/compiler/pipeline/glslang_compat.h"
#include "prism/compiler/pipeline/pass_program.h"
#include "prism/compiler/compile_options.h"
#include "prism/compiler/program_pragmas.h"
#include "prism/compiler/shaderlab/parser.h"

namespace {

// What the compile pipeline does to each preprocessed text (preprocess_stages.cpp).
void rewritePreprocessed(const std::string& text) {
  prism::pipeline::blankUnityPragmas(
      prism::pipeline::privatizeAssignedUniforms(prism::dropUnreachedOptionalDeclarations(text, "vert")));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  prism::DiagnosticList diagnostics;
  auto shader = prism::shaderlab::parseShaderLab(text, "fuzz.shader", diagnostics);
  if (!shader) return 0;
  // PRISM_SHADERLIB_DIR: where the bundled library is when the fuzzer runs away from its build tree.
  static const char* const shaderlib = std::getenv("PRISM_SHADERLIB_DIR");
  const prism::IncludeResolver resolver{{}, shaderlib ? shaderlib : PRISM_FUZZ_SHADERLIB_DIR};
  prism::SourceFileCache files;
  const auto macros = prism::pragmaMacros(prism::CompileOptions{});  // #if on Unity's defines, as compile does
  int programs = 0;
  for (const auto& subShader : shader->subShaders)
    for (const auto& pass : subShader.passes) {
      if (!pass.program || ++programs > 4) continue;  // keep each input fast
      prism::collectProgramPragmas(*pass.program, {resolver, files, true, &macros}, diagnostics);
      std::string program;
      for (const auto& chunk : pass.program->chunks)
        program += prism::pipeline::lineDirective(chunk.start.line, chunk.start.file) + chunk.text + "\n";
      const prism::StageSource source{prism::ShaderStage::Vertex, "vert", program,
                                      prism::pipeline::glslangCompatPreamble(), "fuzz.shader"};
      // As the compile pipeline does: the expansion bound first.
      rewritePreprocessed(program);  // text glslang never made: the passes must not rely on its shape
      if (prism::checkMacroExpansion(source.preamble, source.text, source.fileName, resolver, files, diagnostics))
        if (const auto preprocessed = prism::preprocessStage(source, resolver, files, diagnostics))
          rewritePreprocessed(*preprocessed);
    }
  return 0;
}
