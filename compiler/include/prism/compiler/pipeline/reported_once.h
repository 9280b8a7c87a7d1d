#pragma once
// Diagnostics of many variants, each reported once: every variant of a pass
// tends to hit the same error, and one report with the first variant that
// hit it says all there is.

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

// The note after a stage's first error: "in the vertex stage of pass #1 ..., variant ..."
Diagnostic stageNote(const PassVariants& pass, ShaderStage stage, const std::string& variantText);

}  // namespace prism::pipeline
