#include "prism/compiler/program_pragmas.h"

#include <set>

#include "prism/compiler/pragma_conditions.h"
#include "prism/compiler/shaderlab/pragma_scanner.h"

namespace prism {
namespace {

struct Walk {
  const IncludeContext& context;
  DiagnosticList& diagnostics;
  std::set<std::string> visited;
  std::vector<std::string> chain;  // the files being read, outermost first
  std::vector<variants::Pragma> pragmas;
  std::optional<PragmaConditions> conditions;

  std::string chainText(const std::string& last) const {
    std::string text;
    for (const std::string& file : chain) text += file + " -> ";
    return text + last;
  }

  void scan(const shaderlab::SourceChunk& chunk) {
    for (shaderlab::Directive& directive : shaderlab::scanDirectives(chunk)) {
      using Kind = shaderlab::Directive::Kind;
      if (directive.kind == Kind::Conditional || directive.kind == Kind::Define) {
        if (conditions) conditions->apply(directive);
        continue;
      }
      if (conditions && !conditions->active()) continue;
      if (directive.kind == Kind::Pragma) {
        pragmas.push_back(std::move(directive.pragma));
        continue;
      }
      const std::optional<std::string> path = context.resolver.resolve(directive.includePath, chunk.start.file);
      if (!path) {
        if (context.reportMissing) {
          std::string searched;
          for (const std::string& dir : context.resolver.searchOrder(chunk.start.file))
            searched += (searched.empty() ? "" : ", ") + dir;
          diagnostics.warning(directive.location, "cannot find include '" + directive.includePath +
                                                      "' (searched " + searched + "); its pragmas are not counted");
        }
        continue;
      }
      if (static_cast<int>(chain.size()) >= kMaxIncludeDepth) {
        diagnostics.error(directive.location, "includes nested deeper than " + std::to_string(kMaxIncludeDepth) +
                                                  ": " + chainText(*path));
        return;
      }
      if (!visited.insert(*path).second) continue;
      std::shared_ptr<const std::string> text = context.files.read(*path);
      if (!text) continue;
      chain.push_back(*path);
      scan({*text, {*path, 1, 1}});
      chain.pop_back();
    }
  }
};

}  // namespace

std::vector<variants::Pragma> collectProgramPragmas(const shaderlab::Program& program, const IncludeContext& context,
                                                    DiagnosticList& diagnostics) {
  Walk walk{context, diagnostics, {}, {}, {}, std::nullopt};
  if (context.macros) walk.conditions.emplace(*context.macros);
  for (const shaderlab::SourceChunk& chunk : program.chunks) {
    walk.chain = {chunk.start.file};
    walk.scan(chunk);
  }
  return walk.pragmas;
}

}  // namespace prism
