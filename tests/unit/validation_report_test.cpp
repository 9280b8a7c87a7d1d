// The validation report's text formats against golden files
// (tests/golden/validation/report.expected.*). Re-bless with PRISM_BLESS=1.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <limits>

#include "prism/validation/report_format.h"
#include "run_command.h"

namespace prism::validation {
namespace {

ValidationReport sampleReport() {
  ValidationReport r;
  r.thresholdSteps = 1;
  ValidationCase pass;
  pass.name = "Custom_Shader-gamma-forwardadd-point";
  pass.scene = "forwardadd-point";
  pass.description = "a point light of range 3.5 close to the objects";
  pass.colorSpace = scene::ColorSpace::Gamma;
  pass.variants = {{"Custom/Shader", 1, "ForwardAdd", {"POINT"}}};
  pass.standardModel = true;
  pass.metrics.sameSize = true;
  pass.metrics.pixels = 16384;
  pass.metrics.compared = 15000;
  pass.metrics.maxSteps = 0.0987654;
  pass.metrics.meanSteps = 0.00131;
  pass.metrics.maxLinear = 0.000321;
  pass.metrics.psnr = 97.54321;
  pass.coveredPixels = 9000;
  ValidationCase fail = pass;
  fail.name = "Custom_Shader-gamma-forwardadd-spot";
  fail.scene = "forwardadd-spot";
  fail.variants = {{"Custom/Shader", 1, "ForwardAdd", {"SPOT"}}};
  fail.metrics.maxSteps = 81.019;
  fail.metrics.overThreshold = 5520;
  fail.metrics.worstX = 38;
  fail.metrics.worstY = 55;
  fail.failures = {"max error 81.019/255 at (38, 55) is over 1.000/255 (5520 pixels, 36.800%)"};
  ValidationCase checks;
  checks.name = "Unlit-gamma-forwardbase";
  checks.scene = "forwardbase";
  checks.description = "render checks <only>";
  checks.colorSpace = scene::ColorSpace::Gamma;
  checks.variants = {{"Unlit", 0, "ForwardBase", {}}};
  checks.metrics.psnr = std::numeric_limits<double>::infinity();
  checks.warnings = {"shader 'Unlit' reads uniform '_Foo', which is neither a material property nor set by the engine "
                     "(docs/UNITY.md): it stays 0"};
  r.cases = {pass, fail, checks};
  r.skipped = {{{"Custom/Shader", 2, "ShadowCaster", {}}, "LightMode 'ShadowCaster' is not drawn by the forward renderer"}};
  return r;
}

void expectGolden(const std::string& text, const std::string& file) {
  const std::string path = std::string(test::sourceDir()) + "/tests/golden/validation/" + file;
  if (test::blessing()) {
    test::writeFile(path, text);
    return;
  }
  EXPECT_EQ(text, test::readFileOrEmpty(path)) << "re-bless with PRISM_BLESS=1 after an intended change: " << path;
}

TEST(ValidationReportFormat, MarkdownMatchesGolden) { expectGolden(reportMarkdown(sampleReport()), "report.expected.md"); }
TEST(ValidationReportFormat, HtmlMatchesGolden) { expectGolden(reportHtml(sampleReport()), "report.expected.html"); }
TEST(ValidationReportFormat, JsonMatchesGolden) { expectGolden(reportJson(sampleReport()), "report.expected.json"); }

TEST(ValidationReportFormat, HtmlStartsWithTheFailuresAndLinksFullSizePictures) {
  const std::string html = reportHtml(sampleReport());
  const size_t failures = html.find("<h2>Failures</h2>");
  ASSERT_NE(failures, std::string::npos);
  EXPECT_LT(failures, html.find("<h2>Every case</h2>"));
  EXPECT_NE(html.find("<a href=\"#Custom_Shader-gamma-forwardadd-spot\">"), failures);
  EXPECT_NE(html.find("<a href=\"Custom_Shader-gamma-forwardadd-point.diff.png\"><img "
                      "src=\"Custom_Shader-gamma-forwardadd-point.diff.png\""),
            std::string::npos);
  ValidationReport allPass = sampleReport();
  allPass.cases.erase(allPass.cases.begin() + 1);
  EXPECT_NE(reportHtml(allPass).find("<p>No case failed.</p>"), std::string::npos);
}

TEST(ValidationReportFormat, RenderCheckRowsPrintNoNumbersAgainstTheReference) {
  ValidationCase checks = sampleReport().cases[2];
  checks.metrics.maxSteps = 255;
  checks.metrics.psnr = 5.9;
  const std::string line = caseLine(checks);
  EXPECT_EQ(line, "ok   Unlit-gamma-forwardbase  render checks only: finite values, objects drawn, no Vulkan validation "
                  "message");
  EXPECT_EQ(caseLine(sampleReport().cases[1]),
            "FAIL Custom_Shader-gamma-forwardadd-spot  max  81.019/255  mean  0.0013/255  PSNR   97.5 dB");

  // Neither do the Markdown row and the JSON: there the numbers against the reference are null.
  ValidationReport report;
  report.cases.push_back(checks);
  const std::string markdown = reportMarkdown(report);
  EXPECT_NE(markdown.find("| render checks | - | - | - | - | - | - | pass |"), std::string::npos) << markdown;
  EXPECT_EQ(markdown.find("255.0"), std::string::npos) << markdown;
  EXPECT_EQ(markdown.find("5.9"), std::string::npos) << markdown;
  const nlohmann::json json = nlohmann::json::parse(reportJson(report))["cases"][0];
  for (const char* field : {"maxSteps", "meanSteps", "maxLinear", "meanLinear", "psnr", "compared", "overThreshold", "worst"})
    EXPECT_TRUE(json[field].is_null()) << field << ": " << json[field];
  EXPECT_EQ(json["judgedBy"], "render checks");
}

TEST(ValidationReportFormat, PassesOnlyWithoutFailures) {
  ValidationReport r = sampleReport();
  EXPECT_FALSE(r.passed());
  r.cases.erase(r.cases.begin() + 1);
  EXPECT_TRUE(r.passed());
}

}  // namespace
}  // namespace prism::validation
