#pragma once
// Finds the `#pragma`, `#include`, conditional (`#if`, `#ifdef`, `#ifndef`,
// `#elif`, `#else`, `#endif`) and `#define` / `#undef` lines of program text:
// `\` line continuations are joined first, then comments ignored, as the
// preprocessor does; every directive keeps its place in the file. Evaluating
// the conditionals is the caller's (compiler/pragma_conditions.h).

#include <vector>

#include "prism/compiler/shaderlab/ast.h"
#include "prism/variants/pragma.h"

namespace prism::shaderlab {

struct Directive {
  enum class Kind { Pragma, Include, Conditional, Define };
  Kind kind = Kind::Pragma;
  variants::Pragma pragma;  // Kind::Pragma
  std::string includePath;  // Kind::Include, without its quotes or brackets
  bool angled = false;      // #include <...>
  std::string keyword;      // Kind::Conditional: "if", "ifdef", ...; Kind::Define: "define" or "undef"
  std::string rest;         // Conditional, Define: the text after the keyword
  SourceLocation location;  // of the '#'
};

// Every directive above, in the order they appear.
std::vector<Directive> scanDirectives(const SourceChunk& chunk);

// The pragmas alone.
std::vector<variants::Pragma> scanPragmas(const SourceChunk& chunk);

}  // namespace prism::shaderlab
