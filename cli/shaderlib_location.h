#pragma once
// Where the prism executable finds the bundled shader library: $PRISM_SHADERLIB,
// else beside its own install (PREFIX/bin/prism → PREFIX/share/prism/shaderlib),
// else the source tree it was built from. Libraries never guess this: their
// callers pass it (CompileOptions::includes.shaderlibDir).

#include <string>

namespace prism::cli {

std::string bundledShaderlibDir();

}  // namespace prism::cli
