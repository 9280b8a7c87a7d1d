#pragma once
// Optional library declarations: what the shader library writes between
// `#pragma prism_optional_begin` and `#pragma prism_optional_end` is kept in a
// preprocessed stage only where the code outside such regions reaches it
// (the whole program's code: a function of the other stage counts too).
//
// Why: glslang places every global uniform in `$Global`, used or not, and an
// unused resource still takes SPIR-V ids before the optimizer drops it. The
// library declares Unity's whole set of engine-set uniforms and helpers; a
// shader that reads none of them must compile to the SPIR-V it had without
// them, with a `$Global` that holds only what it can read.
//
// Each top-level declaration (`float4 _Time;`, `samplerCUBE unity_SpecCube0;`)
// or function definition inside a region is one optional item, named by the
// identifier it declares. The items outside regions and the stage's entry
// point (which may be a library function, e.g. vert_img) are the roots; an optional
// item is kept when a kept item names it (transitively), else its characters
// are blanked (newlines and `#` lines stay, so line numbers do not move). The
// markers are blanked too. Text with unbalanced braces is returned unchanged
// for glslang to report.

#include <string>

namespace prism {

std::string dropUnreachedOptionalDeclarations(const std::string& preprocessed, const std::string& entryPoint);

}  // namespace prism
