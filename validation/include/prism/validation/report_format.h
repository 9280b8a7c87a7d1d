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

// One line per case for the terminal: "ok   NAME  max …/255  mean …/255  PSNR … dB", or for a
// shader outside the standard model what its render checks checked (no numbers against a
// reference it was not judged by).
std::string caseLine(const ValidationCase& c);

std::string reportMarkdown(const ValidationReport& report);
std::string reportHtml(const ValidationReport& report);
std::string reportJson(const ValidationReport& report);

}  // namespace prism::validation
