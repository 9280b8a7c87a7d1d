#include "prism/validation/report_format.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace prism::validation {
namespace {

std::string number(double value, int decimals) {
  if (std::isinf(value)) return "inf";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string keywords(const VariantId& v) {
  std::string out;
  for (const std::string& k : v.keywords) out += (out.empty() ? "" : " ") + k;
  return out.empty() ? "(no keywords)" : out;
}

std::string variantsText(const ValidationCase& c) {
  std::string out;
  for (const VariantId& v : c.variants)
    out += (out.empty() ? "" : "; ") + v.lightMode + " " + keywords(v);
  return out;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

size_t failedCases(const ValidationReport& r) {
  size_t n = 0;
  for (const ValidationCase& c : r.cases) n += c.passed() ? 0 : 1;
  return n;
}

std::string summary(const ValidationReport& r) {
  return std::to_string(r.cases.size() - failedCases(r)) + " of " + std::to_string(r.cases.size()) +
         " cases passed; same-model threshold " + number(r.thresholdSteps, 2) + "/255 on non-edge pixels";
}

}  // namespace

std::string imageFile(const ValidationCase& c, const std::string& kind) { return c.name + "." + kind + ".png"; }

std::string reportMarkdown(const ValidationReport& r) {
  std::string out = "# Validation report\n\n" + summary(r) + ".\n\n";
  out += "| case | variants | judged by | max /255 | mean /255 | max linear | PSNR dB | over | edge-masked | result |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ValidationCase& c : r.cases) {
    const reference::ComparisonMetrics& m = c.metrics;
    out += "| " + c.name + " | " + variantsText(c) + " | " + (c.standardModel ? "reference" : "render checks") + " | " +
           number(m.maxSteps, 3) + " | " + number(m.meanSteps, 4) + " | " + number(m.maxLinear, 5) + " | " +
           number(m.psnr, 1) + " | " + number(100 * m.shareOverThreshold(), 3) + "% | " +
           std::to_string(m.pixels - m.compared) + " | " + (c.passed() ? "pass" : "FAIL") + " |\n";
  }
  for (const ValidationCase& c : r.cases) {
    if (c.passed() && c.warnings.empty()) continue;
    out += "\n## " + c.name + (c.passed() ? " passed with warnings" : " failed") + "\n\n";
    for (const std::string& f : c.failures) out += "- " + f + "\n";
    for (const std::string& w : c.warnings) out += "- warning: " + w + "\n";
  }
  if (!r.skipped.empty()) {
    out += "\n## Not exercised\n\n";
    for (const SkippedVariant& s : r.skipped)
      out += "- " + s.variant.shader + " pass " + std::to_string(s.variant.pass) + " " + keywords(s.variant) + ": " +
             s.why + "\n";
  }
  return out;
}

std::string reportHtml(const ValidationReport& r) {
  std::string out =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Validation report</title>\n"
      "<style>body{font-family:sans-serif}td,th{padding:4px 8px;border-bottom:1px solid #ccc;vertical-align:top}"
      "img{width:160px;image-rendering:pixelated}.fail{color:#b00}</style></head><body>\n"
      "<h1>Validation report</h1>\n<p>" +
      htmlEscape(summary(r)) +
      ". Diff: black = equal, red = at the threshold, white = three times it; dark blue = silhouette pixels left "
      "out.</p>\n<table>\n<tr><th>case</th><th>GPU</th><th>reference</th><th>diff</th><th>numbers</th></tr>\n";
  for (const ValidationCase& c : r.cases) {
    const reference::ComparisonMetrics& m = c.metrics;
    out += "<tr><td><b>" + htmlEscape(c.name) + "</b><br>" + htmlEscape(variantsText(c)) + "<br>" +
           htmlEscape(c.description) + "</td>";
    for (const char* kind : {"gpu", "reference", "diff"})
      out += "<td><img src=\"" + htmlEscape(imageFile(c, kind)) + "\" alt=\"" + kind + "\"></td>";
    out += "<td>max " + number(m.maxSteps, 3) + "/255, mean " + number(m.meanSteps, 4) + "/255<br>PSNR " +
           number(m.psnr, 1) + " dB<br>over threshold " + number(100 * m.shareOverThreshold(), 3) + "%<br>" +
           (c.standardModel ? "judged by the reference" : "render checks only") + "<br>";
    out += c.passed() ? "<b>pass</b>" : "<b class=\"fail\">FAIL</b>";
    for (const std::string& f : c.failures) out += "<br><span class=\"fail\">" + htmlEscape(f) + "</span>";
    for (const std::string& w : c.warnings) out += "<br>warning: " + htmlEscape(w);
    out += "</td></tr>\n";
  }
  out += "</table>\n</body></html>\n";
  return out;
}

std::string reportJson(const ValidationReport& r) {
  nlohmann::ordered_json j;
  j["formatVersion"] = 1;  // as every --json output of prism (docs/JSON.md)
  j["passed"] = r.passed();
  j["thresholdSteps"] = r.thresholdSteps;
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const ValidationCase& c : r.cases) {
    const reference::ComparisonMetrics& m = c.metrics;
    nlohmann::ordered_json variants = nlohmann::ordered_json::array();
    for (const VariantId& v : c.variants)
      variants.push_back({{"shader", v.shader}, {"pass", v.pass}, {"lightMode", v.lightMode}, {"keywords", v.keywords}});
    cases.push_back({{"name", c.name},
                     {"scene", c.scene},
                     {"colorSpace", scene::colorSpaceName(c.colorSpace)},
                     {"variants", variants},
                     {"judgedBy", c.standardModel ? "reference" : "render checks"},
                     {"passed", c.passed()},
                     {"failures", c.failures},
                     {"warnings", c.warnings},
                     {"maxSteps", m.maxSteps},
                     {"meanSteps", m.meanSteps},
                     {"maxLinear", m.maxLinear},
                     {"meanLinear", m.meanLinear},
                     {"psnr", std::isinf(m.psnr) ? nlohmann::ordered_json("inf") : nlohmann::ordered_json(m.psnr)},
                     {"pixels", m.pixels},
                     {"compared", m.compared},
                     {"coveredPixels", c.coveredPixels},
                     {"overThreshold", m.overThreshold},
                     {"nonFinite", m.nonFinite},
                     {"worst", {m.worstX, m.worstY}},
                     {"images", {{"gpu", imageFile(c, "gpu")}, {"reference", imageFile(c, "reference")},
                                 {"diff", imageFile(c, "diff")}}}});
  }
  j["cases"] = cases;
  nlohmann::ordered_json skipped = nlohmann::ordered_json::array();
  for (const SkippedVariant& s : r.skipped)
    skipped.push_back({{"shader", s.variant.shader}, {"pass", s.variant.pass}, {"keywords", s.variant.keywords}, {"why", s.why}});
  j["skipped"] = skipped;
  return j.dump(2) + "\n";
}

}  // namespace prism::validation
