#pragma once
// The first step: read and parse the ShaderLab file, expand each pass's
// variants (pragmas of #included files counted), strip them to
// CompileOptions::keepOnly, and read each pass's program.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_options.h"
#include "prism/compiler/pipeline/pass_program.h"
#include "prism/compiler/shader_variants.h"
#include "prism/compiler/shaderlab/ast.h"
#include "prism/compiler/source_files.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::pipeline {

struct ExpandedShader {
  std::unique_ptr<shaderlab::Shader> ast;  // `passes` point into it
  std::vector<PassVariants> passes;
  std::vector<std::optional<PassProgram>> programs;  // per pass; nullopt for a pass without a program
  size_t strippedVariants = 0;                       // left out by CompileOptions::keepOnly
};

// nullopt when the file cannot be read or has errors (in `diagnostics`).
std::optional<ExpandedShader> parseAndExpand(const std::string& path, const CompileOptions& options,
                                             SourceFileCache& files, DiagnosticList& diagnostics);

}  // namespace prism::pipeline
