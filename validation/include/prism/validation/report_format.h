#pragma once
// The validation report as text (docs/VALIDATION.md, "The report"):
// Markdown, HTML with thumbnails, and JSON. Deterministic: fixed number
// formats, cases in the order they ran, no times or paths of the machine.
// Pictures are referred to by imageFile(), relative to the report's folder.

#include <string>

#include "prism/validation/validation.h"

namespace prism::validation {

// "<case>.gpu.png", "<case>.reference.png", "<case>.diff.png" for kind "gpu", "reference", "diff".
std::string imageFile(const ValidationCase& c, const std::string& kind);

std::string reportMarkdown(const ValidationReport& report);
std::string reportHtml(const ValidationReport& report);
std::string reportJson(const ValidationReport& report);

}  // namespace prism::validation
