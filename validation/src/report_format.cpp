#include "prism/validation/report_format.h"
#include "prism/diagnostics/json_text.h"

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

const char* const kRenderChecks = "render checks only: finite values, objects drawn, no Vulkan validation message";

}  // namespace

std::string caseLine(const ValidationCase& c) {
  char line[160];
  if (c.standardModel)
    std::snprintf(line, sizeof line, "  max %7.3f/255  mean %7.4f/255  PSNR %6.1f dB", c.metrics.maxSteps,
                  c.metrics.meanSteps, c.metrics.psnr);
  else
    std::snprintf(line, sizeof line, "  %s", kRenderChecks);
  char head[16];
  std::snprintf(head, sizeof head, "%-4s ", c.passed() ? "ok" : "FAIL");
  return head + c.name + line;
}

std::string imageFile(const ValidationCase& c, const std::string& kind) { return c.name + "." + kind + ".png"; }

std::string reportMarkdown(const ValidationReport& r) {
  std::string out = "# Validation report\n\n" + summary(r) + ".\n\n";
  if (failedCases(r)) {
    out += "## Failures\n\n| case | variants | first failure |\n|---|---|---|\n";
    for (const ValidationCase& c : r.cases)
      if (!c.passed()) out += "| " + c.name + " | " + variantsText(c) + " | " + c.failures.front() + " |\n";
    out += "\n## Every case\n\n";
  }
  out += "| case | variants | judged by | max /255 | mean /255 | max linear | PSNR dB | over | edge-masked | result |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ValidationCase& c : r.cases) {
    const reference::ComparisonMetrics& m = c.metrics;
    // A shader outside the standard model is not compared: its numbers against the reference mean nothing.
    const std::string numbers = c.standardModel
                                    ? number(m.maxSteps, 3) + " | " + number(m.meanSteps, 4) + " | " + number(m.maxLinear, 5) +
                                          " | " + number(m.psnr, 1) + " | " + number(100 * m.shareOverThreshold(), 3) + "% | " +
                                          std::to_string(m.pixels - m.compared)
                                    : "- | - | - | - | - | -";
    out += "| " + c.name + " | " + variantsText(c) + " | " + (c.standardModel ? "reference" : "render checks") + " | " +
           numbers + " | " + (c.passed() ? "pass" : "FAIL") + " |\n";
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
      "<style>body{font-family:sans-serif}table{border-collapse:collapse}td,th{padding:4px 8px;border-bottom:1px solid "
      "#ccc;vertical-align:top;text-align:left}img{width:160px;image-rendering:pixelated}img.diff{width:256px}"
      ".fail{color:#b00}</style></head><body>\n"
      "<h1>Validation report</h1>\n<p>" +
      htmlEscape(summary(r)) + ".</p>\n";
  // What needs looking at first: every failed case, linked to its row.
  if (failedCases(r)) {
    out += "<h2>Failures</h2>\n<table>\n<tr><th>case</th><th>variants</th><th>max /255</th><th>first failure</th></tr>\n";
    for (const ValidationCase& c : r.cases) {
      if (c.passed()) continue;
      out += "<tr><td><a href=\"#" + htmlEscape(c.name) + "\">" + htmlEscape(c.name) + "</a></td><td>" +
             htmlEscape(variantsText(c)) + "</td><td>" + (c.standardModel ? number(c.metrics.maxSteps, 3) : "-") +
             "</td><td class=\"fail\">" + htmlEscape(c.failures.front()) + "</td></tr>\n";
    }
    out += "</table>\n";
  } else {
    out += "<p>No case failed.</p>\n";
  }
  out +=
      "<h2>Every case</h2>\n<p>Diff: the error of each pixel on a log scale from 0.001&times; to 100&times; the "
      "threshold (the bar under each map; the threshold is the green tick), edge pixels left out grey, NaN or Inf "
      "cyan, the worst pixel ringed green. Click a picture for its full size.</p>\n"
      "<table>\n<tr><th>case</th><th>GPU</th><th>reference</th><th>diff</th><th>numbers</th></tr>\n";
  for (const ValidationCase& c : r.cases) {
    const reference::ComparisonMetrics& m = c.metrics;
    out += "<tr id=\"" + htmlEscape(c.name) + "\"><td><b>" + htmlEscape(c.name) + "</b><br>" + htmlEscape(variantsText(c)) +
           "<br>" + htmlEscape(c.description) + "</td>";
    for (const char* kind : {"gpu", "reference", "diff"}) {
      if (!c.standardModel && std::string(kind) != "gpu") {
        out += "<td>not compared</td>";
        continue;
      }
      const std::string file = htmlEscape(imageFile(c, kind));
      out += "<td><a href=\"" + file + "\"><img src=\"" + file + "\" alt=\"" + kind + "\"" +
             (std::string(kind) == "diff" ? " class=\"diff\"" : "") + "></a></td>";
    }
    out += "<td>";
    if (c.standardModel)
      out += "max " + number(m.maxSteps, 3) + "/255" +
             (m.worstX >= 0 ? " at (" + std::to_string(m.worstX) + ", " + std::to_string(m.worstY) + ")" : "") + ", mean " + number(m.meanSteps, 4) + "/255<br>PSNR " + number(m.psnr, 1) + " dB<br>over threshold " +
             number(100 * m.shareOverThreshold(), 3) + "%<br>judged by the reference<br>";
    else
      out += htmlEscape(kRenderChecks) + "<br>";
    out += c.passed() ? "<b>pass</b>" : "<b class=\"fail\">FAIL</b>";
    for (const std::string& f : c.failures) out += "<br><span class=\"fail\">" + htmlEscape(f) + "</span>";
    for (const std::string& w : c.warnings) out += "<br>warning: " + htmlEscape(w);
    out += "</td></tr>\n";
  }
  out += "</table>\n";
  if (!r.skipped.empty()) {
    out += "<h2>Not exercised</h2>\n<ul>\n";
    for (const SkippedVariant& s : r.skipped)
      out += "<li>" + htmlEscape(s.variant.shader + " pass " + std::to_string(s.variant.pass) + " " + keywords(s.variant) +
                                 ": " + s.why) + "</li>\n";
    out += "</ul>\n";
  }
  out += "</body></html>\n";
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
    // Numbers against the reference only where the case was judged by it; a
    // render-checked case's comparison means nothing, so those are null.
    const auto judged = [&](const nlohmann::ordered_json& value) {
      return c.standardModel ? value : nlohmann::ordered_json(nullptr);
    };
    const nlohmann::ordered_json psnr =
        std::isinf(m.psnr) ? nlohmann::ordered_json("inf") : nlohmann::ordered_json(m.psnr);
    cases.push_back({{"name", c.name},
                     {"scene", c.scene},
                     {"colorSpace", scene::colorSpaceName(c.colorSpace)},
                     {"variants", variants},
                     {"judgedBy", c.standardModel ? "reference" : "render checks"},
                     {"passed", c.passed()},
                     {"failures", c.failures},
                     {"warnings", c.warnings},
                     {"maxSteps", judged(m.maxSteps)},
                     {"meanSteps", judged(m.meanSteps)},
                     {"maxLinear", judged(m.maxLinear)},
                     {"meanLinear", judged(m.meanLinear)},
                     {"psnr", judged(psnr)},
                     {"pixels", m.pixels},
                     {"compared", judged(m.compared)},
                     {"coveredPixels", c.coveredPixels},
                     {"overThreshold", judged(m.overThreshold)},
                     {"withinTexelAllowance", judged(m.withinAllowance)},
                     {"nonFinite", m.nonFinite},
                     {"worst", judged({m.worstX, m.worstY})},
                     {"images", {{"gpu", imageFile(c, "gpu")}, {"reference", imageFile(c, "reference")},
                                 {"diff", imageFile(c, "diff")}}}});
  }
  j["cases"] = cases;
  nlohmann::ordered_json skipped = nlohmann::ordered_json::array();
  for (const SkippedVariant& s : r.skipped)
    skipped.push_back({{"shader", s.variant.shader}, {"pass", s.variant.pass}, {"keywords", s.variant.keywords}, {"why", s.why}});
  j["skipped"] = skipped;
  return jsonText(j, 2) + "\n";
}

}  // namespace prism::validation
