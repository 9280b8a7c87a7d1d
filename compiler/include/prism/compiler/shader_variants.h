#pragma once
// The variants of every pass of a parsed shader: the step between the
// ShaderLab front end and the compiler back end.

#include <cstddef>
#include <optional>
#include <vector>

#include "prism/compiler/program_pragmas.h"
#include "prism/compiler/shaderlab/ast.h"
#include "prism/variants/expansion.h"
#include "prism/variants/shortcut_table.h"

namespace prism {

struct PassVariants {
  const shaderlab::Pass* pass = nullptr;
  size_t subShader = 0;           // index of the SubShader
  size_t index = 0;               // index among all passes of the shader
  std::optional<size_t> snippet;  // index among passes with a program
  variants::VariantSet variants;  // empty for passes without a program
  std::vector<variants::Pragma> pragmas;  // all of the program's, included files too when read
  std::optional<size_t> strippedVariants;  // variants a collection left out, when one was given
};

// With `includes`, pragmas in #included files count too; without, only the
// program text in the .shader file is read.
std::vector<PassVariants> expandShaderVariants(const shaderlab::Shader& shader,
                                               const variants::ShortcutTable& shortcuts,
                                               const variants::ExpansionOptions& options,
                                               DiagnosticList& diagnostics,
                                               const IncludeContext* includes = nullptr);

}  // namespace prism
