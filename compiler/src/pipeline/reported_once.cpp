#include "prism/compiler/pipeline/reported_once.h"

namespace prism::pipeline {

void ReportedOnce::append(const DiagnosticList& from, DiagnosticList& to, const Diagnostic& where) {
  bool keeping = false;
  bool whereAdded = false;
  for (const Diagnostic& d : from) {
    if (d.severity != Severity::Note) {
      keeping = seen_.emplace(d.location.file, d.location.line, d.location.column, d.message).second;
      if (keeping) {
        to.add(d);
        if (!whereAdded && d.severity == Severity::Error) {
          to.add(where);
          whereAdded = true;
        }
      }
    } else if (keeping) {
      to.add(d);
    }
  }
}

std::string describePass(const PassVariants& pass) {
  std::string text = "pass #" + std::to_string(pass.index);
  if (!pass.pass->name.empty()) text += " '" + pass.pass->name + "'";
  if (const std::string* lightMode = shaderlab::findTag(pass.pass->tags, "LightMode"))
    text += " (LightMode " + *lightMode + ")";
  return text;
}

Diagnostic stageNote(const PassVariants& pass, ShaderStage stage, const std::string& variantText) {
  return {Severity::Note, pass.pass->program->location,
          "in the " + std::string(stageName(stage)) + " stage of " + describePass(pass) + ", variant " + variantText};
}

}  // namespace prism::pipeline
