#include "prism/compiler/compile_options.h"

namespace prism {

const variants::ShortcutTable& shortcutTableOf(const CompileOptions& options) {
  return options.shortcuts ? *options.shortcuts : variants::ShortcutTable::builtin();
}

const UnityProfile& unityProfileOf(const CompileOptions& options) {
  return options.unityProfile ? *options.unityProfile : *UnityProfileTable::builtin().find(kDefaultUnityVersion);
}

std::vector<std::string> macroKeyFields(const CompileOptions& options) {
  const UnityProfile& profile = unityProfileOf(options);
  std::vector<std::string> fields = {"unity " + profile.version + " tier " + std::to_string(options.tier) + " profile " +
                                     profileHash(profile, options.tier)};
  for (const MacroEdit& edit : options.macroEdits) fields.push_back(edit.text());
  return fields;
}

}  // namespace prism
