#pragma once
// Diagnostics of many variants, each reported once: every variant of a pass
// tends to hit the same error, and one report with the first variant that
// hit it says all there is.

#include <optional>
#include <set>
#include <string>
#include <tuple>

#include "prism/compiler/glslang_frontend.h"
#include "prism/compiler/shader_variants.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::pipeline {

class ReportedOnce {
 public:
  // Copies `from` into `to`, dropping a warning or error (and its notes)
  // already copied; `where` follows the first new error.
  void append(const DiagnosticList& from, DiagnosticList& to, const Diagnostic& where);

 private:
  std::set<std::tuple<std::string, int, int, std::string>> seen_;
};

// "pass #1 'NAME' (LightMode ForwardAdd)"
std::string describePass(const PassVariants& pass);

// The stage whose entry point's body holds `at`, found in a preprocessed
// stage text (its #line directives give the original lines); nullopt when
// neither does. glslang checks every function of the text in each stage, so
// an error inside frag() fails the vertex stage too, and is reported first
// from there: this names the stage the code belongs to.
std::optional<ShaderStage> stageHolding(const std::string& preprocessed, const std::string& vertexEntry,
                                        const std::string& fragmentEntry, const SourceLocation& at);

// The note after a stage's first error: "in the vertex stage of pass #1 ..., variant ..."
Diagnostic stageNote(const PassVariants& pass, ShaderStage stage, const std::string& variantText);

}  // namespace prism::pipeline
