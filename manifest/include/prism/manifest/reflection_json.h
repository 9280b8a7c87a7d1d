#pragma once
// Reflection as the manifest writes it under each blob, and read back (for
// `prism reflect` and the runtime).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "prism/manifest/reflection.h"

namespace prism {

nlohmann::ordered_json reflectionJson(const StageReflection& reflection);

// nullopt, with `error` set, when a key is missing or has the wrong type.
std::optional<StageReflection> reflectionFromJson(const nlohmann::json& json, std::string& error);

}  // namespace prism
