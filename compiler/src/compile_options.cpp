#include "prism/compiler/compile_options.h"

namespace prism {

const variants::ShortcutTable& shortcutTableOf(const CompileOptions& options) {
  return options.shortcuts ? *options.shortcuts : variants::ShortcutTable::builtin();
}

}  // namespace prism
