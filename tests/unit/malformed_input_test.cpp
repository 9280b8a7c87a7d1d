// Every reader of user input, given every malformed variant of a real input
// that is cheap to make: no exception escapes, and a refused input always says
// why. JSON readers get each value deleted or retyped in turn; the OBJ and PNG
// readers get every truncation and byte flips of real files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/compiler/variant_collection.h"
#include "prism/diagnostics/json_document.h"
#include "prism/scene/mesh.h"
#include "prism/scene/png.h"
#include "prism/scene/scene.h"
#include "run_command.h"
#include "temp_dir.h"

namespace prism {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<fs::path> examples(const std::string& suffix) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(std::string(test::sourceDir()) + "/examples/scenes")) {
    const std::string name = entry.path().filename().string();
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// Calls `visit` with the document once per mutation: every object member
// deleted, every array element removed, and every value replaced by each
// value of another type.
void forEachMutation(const ordered_json& document, const std::function<void(const std::string&, const std::string&)>& visit) {
  const std::vector<ordered_json> replacements = {nullptr, true, -1, 1e300, "text", ordered_json::array(),
                                                  ordered_json::object()};
  const ordered_json flat = document.flatten();
  std::vector<std::string> pointers;
  for (const auto& [pointer, value] : flat.items()) {
    // Every ancestor of a leaf is a value too.
    for (std::string p = pointer; !p.empty(); p = p.substr(0, p.rfind('/'))) pointers.push_back(p);
  }
  std::sort(pointers.begin(), pointers.end());
  pointers.erase(std::unique(pointers.begin(), pointers.end()), pointers.end());
  for (const std::string& pointer : pointers) {
    const ordered_json::json_pointer at(pointer);
    ordered_json deleted = document;
    ordered_json& parent = deleted[at.parent_pointer()];
    if (parent.is_object()) parent.erase(at.back());
    if (parent.is_array()) parent.erase(parent.begin() + std::stol(at.back()));
    visit(deleted.dump(), "deleting " + pointer);
    for (const ordered_json& replacement : replacements) {
      ordered_json retyped = document;
      retyped[at] = replacement;
      visit(retyped.dump(), pointer + " = " + replacement.dump());
    }
  }
}

// A refused input names its problem, in the file it read; nothing escapes as
// an exception.
template <typename Parse>
void expectEveryMutationHandled(const fs::path& file, Parse parse) {
  const std::string text = readText(file);
  const ordered_json document = ordered_json::parse(text);
  int refused = 0, mutations = 0;
  forEachMutation(document, [&](const std::string& mutated, const std::string& what) {
    ++mutations;
    DiagnosticList diagnostics;
    bool accepted = false;
    try {
      accepted = parse(mutated, file.string(), diagnostics);
    } catch (const std::exception& e) {
      ADD_FAILURE() << file.filename() << ", " << what << ": exception escaped: " << e.what();
      return;
    }
    if (!accepted) {
      ++refused;
      EXPECT_TRUE(diagnostics.hasErrors()) << file.filename() << ", " << what << ": refused without an error";
    }
    for (const Diagnostic& d : diagnostics.items())
      EXPECT_EQ(d.location.file, file.string()) << file.filename() << ", " << what << ": " << d.message;
  });
  EXPECT_GT(mutations, 0);
  // The readers check types: most mutations of a valid file are refused.
  EXPECT_GT(refused, mutations / 4) << file.filename();
}

TEST(MalformedInput, SceneReaderRefusesEveryDeletedOrRetypedValueCleanly) {
  const std::vector<fs::path> scenes = examples(".scene.json");
  ASSERT_GE(scenes.size(), 10u);
  for (const fs::path& scene : scenes)
    expectEveryMutationHandled(scene, [](const std::string& text, const std::string& path, DiagnosticList& d) {
      return scene::parseScene(text, path, d).has_value();
    });
}

TEST(MalformedInput, CollectionReaderRefusesEveryDeletedOrRetypedValueCleanly) {
  const std::vector<fs::path> collections = examples(".expected.collection.json");
  ASSERT_GE(collections.size(), 10u);
  for (const fs::path& collection : collections)
    expectEveryMutationHandled(collection, [](const std::string& text, const std::string& path, DiagnosticList& d) {
      return parseCollection(text, path, d).has_value();
    });
}

// A number beyond a double's range is nlohmann's out_of_range, not a parse
// error: it must become a diagnostic like any other bad JSON.
TEST(MalformedInput, NumberBeyondDoubleRangeIsAnError) {
  for (const char* text : {R"({"image": {"width": 1e309}})", "[1e999]", "-1e400"}) {
    DiagnosticList diagnostics;
    EXPECT_FALSE(parseJsonDocument(text, "big.json", diagnostics)) << text;
    ASSERT_EQ(diagnostics.items().size(), 1u) << text;
    EXPECT_EQ(diagnostics.items()[0].location.file, "big.json");
    EXPECT_NE(diagnostics.items()[0].message.find("invalid JSON: "), std::string::npos)
        << diagnostics.items()[0].message;
  }
  DiagnosticList diagnostics;
  EXPECT_FALSE(scene::parseScene(R"({"camera": {"position": [0, 1e309, 0]}})", "s.scene.json", diagnostics));
  EXPECT_TRUE(diagnostics.hasErrors());
}

TEST(MalformedInput, ObjReaderHandlesEveryTruncationAndGarbledLine) {
  const std::string source = std::string(test::sourceDir()) + "/examples/scenes/meshes/pyramid.obj";
  const std::string text = readText(source);
  ASSERT_FALSE(text.empty());
  for (size_t length = 0; length <= text.size(); ++length) {
    DiagnosticList diagnostics;
    const std::optional<scene::Mesh> mesh = scene::parseObj(text.substr(0, length), "cut.obj", diagnostics);
    if (!mesh) {
      EXPECT_TRUE(diagnostics.hasErrors()) << "cut at " << length;
    }
  }
  for (const char* garbage : {"f 1 2 99999999999999999999", "f -5 -6 -7", "v nan inf -inf", "f 1/2/3/4 1 1",
                              "v 1e999 0 0", "f", "vn", "vt 0", "f 0 0 0"}) {
    DiagnosticList diagnostics;
    const std::optional<scene::Mesh> mesh = scene::parseObj(text + garbage + "\n", "garbled.obj", diagnostics);
    if (!mesh) {
      EXPECT_TRUE(diagnostics.hasErrors()) << garbage;
    }
  }
}

TEST(MalformedInput, PngReaderHandlesTruncationsAndFlippedBytes) {
  const std::string source = std::string(test::sourceDir()) + "/tests/fixtures/images/rgba8-3x2.png";
  const std::string bytes = readText(source);
  ASSERT_GT(bytes.size(), 32u);
  test::TempDir dir;
  const std::string file = dir.str() + "/bad.png";
  auto load = [&](const std::string& content, const std::string& what) {
    std::ofstream(file, std::ios::binary) << content;
    DiagnosticList diagnostics;
    const std::optional<scene::Image> image = scene::loadPng(file, diagnostics);
    if (!image) {
      EXPECT_TRUE(diagnostics.hasErrors()) << what;
    }
  };
  for (size_t length = 0; length < bytes.size(); ++length) load(bytes.substr(0, length), "cut at " + std::to_string(length));
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
    load(flipped, "byte " + std::to_string(i) + " flipped");
  }
}

}  // namespace
}  // namespace prism
