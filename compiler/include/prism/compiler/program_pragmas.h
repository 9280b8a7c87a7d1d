#pragma once
// The pragmas of a program including those of the files it #includes, in the
// order a preprocessor would meet them: an included file's pragmas stand where
// its #include is.

#include <string>
#include <utility>
#include <vector>

#include "prism/compiler/shaderlab/ast.h"
#include "prism/compiler/source_files.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism {

struct IncludeContext {
  const IncludeResolver& resolver;
  SourceFileCache& files;
  // How an #include that cannot be found is reported: `prism variants` warns
  // (its pragmas are not counted), the compiler leaves it to the compile step.
  bool reportMissing = true;
  // The macros defined before the program (pragmaMacros): with them the
  // conditionals are evaluated and a pragma or #include in a branch not
  // compiled does not count; without, every pragma counts.
  const std::vector<std::pair<std::string, std::string>>* macros = nullptr;
};

// Each file is read once per program, so guarded headers included twice count
// once. Includes nested deeper than
// kMaxIncludeDepth are an error showing the chain.
constexpr int kMaxIncludeDepth = 64;

std::vector<variants::Pragma> collectProgramPragmas(const shaderlab::Program& program, const IncludeContext& context,
                                                    DiagnosticList& diagnostics);

}  // namespace prism
