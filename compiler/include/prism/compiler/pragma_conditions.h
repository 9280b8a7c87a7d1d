#pragma once
// Which pragmas a preprocessor would see: the conditionals around them
// evaluated as Unity's caching preprocessor does when it collects pragmas,
// with the macros known before any variant exists (the Unity profile's, the
// pass's UNITY_PASS_*, -D/-U) and the #define / #undef lines met so far. The
// variant's keywords are not defined, SHADER_TARGET neither (the pragmas set it).
// A condition this small evaluator cannot read (a function-like macro, a
// floating-point literal) counts as true, so nothing it does not understand
// is ever dropped.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/shaderlab/pragma_scanner.h"

namespace prism {

class PragmaConditions {
 public:
  explicit PragmaConditions(const std::vector<std::pair<std::string, std::string>>& macros);

  // Follows one conditional or #define/#undef directive.
  void apply(const shaderlab::Directive& directive);
  // Whether the text at this point is compiled.
  bool active() const { return frames_.empty() || frames_.back().active; }

  // The value of a #if expression with the macros as they are; nullopt when it cannot be read.
  std::optional<long long> evaluate(const std::string& expression) const;

 private:
  struct Frame {
    bool active = true;        // this branch is compiled
    bool taken = false;        // a branch of this #if chain was compiled
    bool parentActive = true;  // the text around the #if is compiled
    bool unknown = false;      // a condition could not be read: every branch counts
  };
  std::map<std::string, std::string> macros_;
  std::vector<Frame> frames_;
};

}  // namespace prism
