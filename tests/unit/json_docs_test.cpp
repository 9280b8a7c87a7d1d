// docs/JSON.md documents every field of every --json output: each member name
// a command prints, on success and on failure, is written in backquotes in
// that command's section (or, for diagnostics, in the introduction).

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "run_command.h"
#include "temp_dir.h"

namespace prism::test {
namespace {

namespace fs = std::filesystem;

// Members whose names are data, not fields: uniform, texture, light mode or
// queue names; and objects documented elsewhere (the manifest's shapes, in
// docs/COMPILER.md), which the manifest's own tests check.
const std::set<std::string> kDataMaps = {"uniforms",      "textures",   "drawsPerLightMode", "drawsPerQueue", "reflection",
                                         "renderState",   "properties", "tags",              "keywordSets",   "keywords",
                                         "usedInScene"};

// The identifiers written in backquotes in each "## `prism ...`" section, by
// the section's title; "" is the text before the first section.
std::map<std::string, std::set<std::string>> documentedNames() {
  const std::string text = readFileOrEmpty(std::string(sourceDir()) + "/docs/JSON.md");
  // The sections' texts first: a quoted span may run over a line end.
  std::map<std::string, std::string> texts;
  std::string section;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.rfind("## ", 0) == 0) section = line.substr(3);
    else texts[section] += line + "\n";
  }
  std::map<std::string, std::set<std::string>> sections;
  const std::regex quoted("`([^`]*)`"), identifier("[A-Za-z_][A-Za-z0-9_]*");
  for (const auto& [title, body] : texts) {
    std::set<std::string>& names = sections[title];
    for (std::sregex_iterator q(body.begin(), body.end(), quoted), qEnd; q != qEnd; ++q) {
      const std::string inside = (*q)[1];
      for (std::sregex_iterator i(inside.begin(), inside.end(), identifier), iEnd; i != iEnd; ++i) names.insert(i->str());
    }
  }
  return sections;
}

// Every member name in `j`, as "path.name" for the message, not descending into kDataMaps.
void memberNames(const nlohmann::json& j, const std::string& path, std::map<std::string, std::string>& out) {
  if (j.is_array()) {
    for (const auto& element : j) memberNames(element, path + "[]", out);
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      out.emplace(key, path + "." + key);
      if (!kDataMaps.count(key)) memberNames(value, path + "." + key, out);
    }
  }
}

struct Output {
  std::string section;  // the title in docs/JSON.md
  std::string what;     // for messages
  std::string text;
};

TEST(JsonDocs, EveryFieldAnOutputPrintsIsDocumentedInItsSection) {
  TempDir dir;
  const std::string d = dir.str();
  const std::string tutorial = "examples/tutorial/My First Lighting Shader.shader";
  const std::string scene = "examples/scenes/spotlight.scene.json";
  std::vector<Output> outputs;
  auto run = [&](const std::string& section, const std::vector<std::string>& args) {
    const CommandResult r = runPrism(args);
    std::string what;
    for (const std::string& a : args) what += a + " ";
    outputs.push_back({section, what, r.out});
  };
  const std::string compile = "`prism compile --json`", variants = "`prism variants --json`",
                    reflect = "`prism reflect --json`", render = "`prism render --json`",
                    validate = "`prism validate --json`";
  run(compile, {"compile", "--no-cache", "--json", tutorial, "-o", d + "/out"});
  run(compile, {"compile", "--cache", d + "/cache", "--shard", "1/2", "--json", tutorial, "-o", d + "/shard"});
  run(compile, {"compile", "--no-cache", "--remote-cache", "http://127.0.0.1:9", "--remote-timeout", "1", "--json", tutorial,
                "-o", d + "/remote"});
  run(compile, {"compile", "--json", "no/such.shader", "-o", d + "/none"});
  run(variants, {"variants", "--json", tutorial, "--scene", scene});
  run(variants, {"variants", "--json", "tests/golden/surface/addshadow.shader", "no/such.shader"});
  run(reflect, {"reflect", "--json", d + "/out/My First Lighting Shader.manifest.json"});
  run(reflect, {"reflect", "--json", "no/such.manifest.json"});
  run(render, {"render", "--json", scene, "-o", d + "/spot.png", "--frame-debug", d + "/frames"});
  run(render, {"render", "--json", "tests/fixtures/render/spot-needs-missing-variant.scene.json", "-o", d + "/x.png",
               "--allow-fallback"});
  run(render, {"render", "--json", "no/such.scene.json", "-o", d + "/y.png"});
  outputs.push_back({"`prism render --frame-debug DIR`: `DIR/draws.json`", "draws.json",
                     readFileOrEmpty(d + "/frames/draws.json")});
  run(validate, {"validate", "--json", "--size", "16x16", "--color-space", "gamma", "-I", "examples/tutorial", tutorial});
  run(validate, {"validate", "--json", "--model", "none", "--size", "16x16", "--color-space", "gamma",
                 "tests/fixtures/render/directional-and-point-only.shader"});
  run(validate, {"validate", "--json", "no/such.shader"});

  const auto documented = documentedNames();
  ASSERT_FALSE(documented.empty());
  const std::set<std::string>& everywhere = documented.at("");  // formatVersion, the diagnostic's fields
  for (const Output& o : outputs) {
    const nlohmann::json j = nlohmann::json::parse(o.text, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << o.what << "printed no JSON: " << o.text;
    EXPECT_EQ(j.value("formatVersion", 0), 1) << o.what;
    ASSERT_TRUE(documented.count(o.section)) << "docs/JSON.md has no section " << o.section;
    const std::set<std::string>& names = documented.at(o.section);
    std::map<std::string, std::string> printed;
    memberNames(j, "", printed);
    for (const auto& [name, path] : printed)
      EXPECT_TRUE(names.count(name) || everywhere.count(name))
          << o.what << "prints " << path << ", which docs/JSON.md's section " << o.section << " does not name";
  }
}

}  // namespace
}  // namespace prism::test
