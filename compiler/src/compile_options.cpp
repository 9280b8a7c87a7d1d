#include "prism/compiler/compile_options.h"

namespace prism {

const char* colorSpaceName(ColorSpace space) { return space == ColorSpace::Gamma ? "gamma" : "linear"; }

const variants::ShortcutTable& shortcutTableOf(const CompileOptions& options) {
  return options.shortcuts ? *options.shortcuts : variants::ShortcutTable::builtin();
}

}  // namespace prism
