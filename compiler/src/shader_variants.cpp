#include "prism/compiler/shader_variants.h"

#include "prism/compiler/pipeline/unity_defines.h"
#include "prism/variants/keyword_pragmas.h"

namespace prism {

std::vector<PassVariants> expandShaderVariants(const shaderlab::Shader& shader,
                                               const variants::ShortcutTable& shortcuts,
                                               const variants::ExpansionOptions& options,
                                               DiagnosticList& diagnostics, const IncludeContext* includes) {
  std::vector<PassVariants> result;
  size_t snippet = 0;
  for (size_t s = 0; s < shader.subShaders.size(); ++s) {
    for (const shaderlab::Pass& pass : shader.subShaders[s].passes) {
      PassVariants entry;
      entry.pass = &pass;
      entry.subShader = s;
      entry.index = result.size();
      if (pass.program) {
        entry.snippet = snippet++;
        entry.pragmas = includes ? collectProgramPragmas(*pass.program, *includes, diagnostics) : pass.program->pragmas;
        const variants::KeywordPragmas pragmas = variants::collectKeywordPragmas(entry.pragmas, shortcuts, diagnostics);
        entry.variants = variants::expandVariants(pragmas, options, pass.program->location, diagnostics,
                                                  options.onlyFor ? options.onlyFor(entry.index) : nullptr);
      }
      result.push_back(std::move(entry));
    }
  }
  return result;
}

}  // namespace prism
