#pragma once
// Unity's built-in shaders as a conformance corpus (../shared/unity/README.md):
// found at ../shared/unity from the source tree or where PRISM_UNITY_SHADERS
// points. Tests that need it skip, saying so, when it is absent.

#include <optional>
#include <string>

namespace prism::test {

// The corpus folder (holding builtin_shaders-5.4.6f3/, ...), if present.
std::optional<std::string> unityCorpus();

// The message a test skips with when the corpus is absent.
std::string unityCorpusMissing();

}  // namespace prism::test
