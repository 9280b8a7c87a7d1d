// prism reflect: the reflection of compiled stages, as a table or JSON.

#include <cstdio>
#include <cstring>
#include <map>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "../command_preamble.h"
#include "../variants_report.h"
#include "commands.h"
#include "prism/compiler/manifest_blobs.h"
#include "prism/compiler/reflection.h"
#include "prism/manifest/manifest_reader.h"
#include "prism/io/read_file.h"
#include "prism/manifest/content_hash.h"
#include "prism/manifest/manifest_writer.h"
#include "prism/diagnostics/json_text.h"

namespace prism::cli {
namespace {

const char* const kUsage = R"(usage: prism reflect [options] MANIFEST.json|FILE.spv|-

Shows what each stage exposes: uniform and storage buffers with member offsets
and sizes (a struct's members under it), textures, separate images and samplers
with set and binding, stage inputs and outputs with locations and HLSL semantics.
`-` reads a manifest or a SPIR-V module from standard input (a manifest's blobs are
then read from the current folder).

options:
  --json                       print JSON instead of tables
  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 success, 1 errors in the input, 2 bad usage
)";

struct VariantUse {
  size_t pass = 0;
  std::vector<std::string> keywords;
};

struct Titled {
  std::string title;  // what the blob is: file, stage, variants that use it
  std::string hash;   // the SHA-256 of its SPIR-V
  std::string file;   // blobs/HASH.spv in a manifest, else the .spv given
  uint64_t bytes = 0;
  std::vector<VariantUse> usedBy;  // empty for a .spv file
  StageReflection reflection;
};

std::string pad(std::string text, size_t width, bool right = false) {
  if (text.size() >= width) return text;
  return right ? std::string(width - text.size(), ' ') + text : text + std::string(width - text.size(), ' ');
}

// A left-aligned column that keeps one space after a value wider than it.
std::string column(const std::string& text, size_t width) { return text.size() >= width ? text + " " : pad(text, width); }

// Members, a struct's own members indented under it (offsets within the struct).
void printMembers(std::ostream& out, const std::vector<BufferMember>& members, const std::string& indent) {
  for (const BufferMember& m : members) {
    std::string name = m.name;
    for (uint32_t n : m.arraySizes) name += n == 0 ? "[]" : "[" + std::to_string(n) + "]";
    out << indent << pad(std::to_string(m.offset), 7, true) << pad(std::to_string(m.size), 6, true) << "  "
        << column(m.type, 8) << name << (m.rowMajor ? "  (row major)" : "")
        << (m.arrayStride && !m.members.empty() ? "  stride " + std::to_string(m.arrayStride) : "") << "\n";
    printMembers(out, m.members, indent + "  ");
  }
}

void printTable(std::ostream& out, const Titled& entry) {
  const StageReflection& r = entry.reflection;
  out << entry.title << "\n";
  for (const UniformBuffer& b : r.uniformBuffers) {
    out << "  uniform buffer " << b.name << "  set " << b.set << " binding " << b.binding << ", " << b.size
        << " bytes\n";
    out << "    " << pad("offset", 7, true) << pad("size", 6, true) << "  " << pad("type", 8) << "name\n";
    printMembers(out, b.members, "    ");
  }
  for (const StorageBuffer& b : r.storageBuffers) {
    out << "  storage buffer " << b.name << "  set " << b.set << " binding " << b.binding << ", " << b.size
        << " bytes + elements" << (b.readOnly ? ", read only" : ", read-write") << "\n";
    out << "    " << pad("offset", 7, true) << pad("size", 6, true) << "  " << pad("type", 8) << "name\n";
    printMembers(out, b.members, "    ");
  }
  if (!r.textures.empty()) {
    out << "  textures\n    " << pad("set", 4) << pad("binding", 8) << pad("dim", 5) << "name\n";
    for (const TextureBinding& t : r.textures)
      out << "    " << pad(std::to_string(t.set), 4) << pad(std::to_string(t.binding), 8) << column(t.dimension, 5)
          << t.name << "\n";
  }
  for (const auto* list : {&r.images, &r.samplers}) {
    if (list->empty()) continue;
    out << (list == &r.images ? "  separate images\n" : "  separate samplers\n") << "    " << pad("set", 4)
        << pad("binding", 8) << pad("dim", 8) << "name\n";
    for (const TextureBinding& t : *list)
      out << "    " << pad(std::to_string(t.set), 4) << pad(std::to_string(t.binding), 8) << pad(t.dimension, 8)
          << t.name << "\n";
  }
  for (const auto* io : {&r.inputs, &r.outputs}) {
    if (io->empty()) continue;
    out << (io == &r.inputs ? "  inputs\n" : "  outputs\n") << "    " << pad("loc", 4) << pad("type", 7)
        << pad("semantic", 14) << "name\n";
    for (const StageVariable& v : *io)
      out << "    " << pad(std::to_string(v.location), 4) << pad(v.type, 7) << pad(v.semantic, 14) << v.name << "\n";
  }
  if (r.pushConstants) out << "  push constants " << r.pushConstants->name << ", " << r.pushConstants->size << " bytes\n";
}

// The blobs of a manifest, each titled with the variants that use it.
bool readManifest(const std::string& path, const std::string& text, std::vector<Titled>& out,
                  DiagnosticList& diagnostics) {
  auto parsed = manifest::parseManifest(text, path, diagnostics);
  // What a manifest says is shown only when its blobs are there and are what it says.
  if (!parsed || !readCheckedBlobs(*parsed, path, diagnostics)) return false;
  std::map<std::string, std::vector<VariantUse>> users;
  for (const manifest::Pass& pass : parsed->passes)
    for (const manifest::Variant& variant : pass.variants)
      for (const std::string* hash : {&variant.vertexBlob, &variant.fragmentBlob})
        users[*hash].push_back({pass.index, variant.keywords});
  for (auto& [hash, blob] : parsed->blobs) {
    std::string title = manifest::blobFileName(hash) + " (" + stageName(blob.reflection.stage) + ", " +
                        blob.reflection.entryPoint + ", " + std::to_string(blob.bytes) + " bytes)";
    for (const VariantUse& use : users[hash]) {
      std::string keywords;
      for (const std::string& k : use.keywords) keywords += (keywords.empty() ? "" : " ") + k;
      if (keywords.empty()) keywords = "<no keywords defined>";
      title += "\n  used by pass #" + std::to_string(use.pass) + " " + keywords;
    }
    out.push_back({title, hash, manifest::blobFileName(hash), blob.bytes, users[hash], std::move(blob.reflection)});
  }
  return true;
}

// A .spv file, or standard input that starts with SPIR-V's magic number.
bool isSpirv(const std::string& argument, const std::string& bytes) {
  if (argument != "-") return std::filesystem::path(argument).extension() == ".spv";
  uint32_t magic = 0;
  if (bytes.size() >= 4) std::memcpy(&magic, bytes.data(), 4);
  return magic == 0x07230203u;
}

const CommandSpec kCommand{
    "reflect",
    kUsage,
    {{"json"}},
    OutputOption::None,
    /*missingOutput=*/"",
    /*minPositional=*/1,
    /*maxPositional=*/1,
    /*badPositionalCount=*/"give one manifest or .spv file"};

}  // namespace

int runReflectCommand(const std::vector<std::string>& args) {
  const CommandStart commandLine = startCommand(kCommand, args);
  if (commandLine.exitNow) return *commandLine.exitNow;
  const CommandArguments& command = commandLine.arguments;
  const ParsedArguments& parsed = command.parsed;
  const std::string path = inputName(parsed.positional[0]);
  DiagnosticList diagnostics;
  std::vector<Titled> entries;
  if (const std::optional<std::string> bytes = readInput(parsed.positional[0], diagnostics)) {
    if (isSpirv(parsed.positional[0], *bytes)) {
      if (bytes->size() % 4 != 0 || bytes->size() < 20) {
        diagnostics.error({path, 0, 0}, "not a SPIR-V module: its size is not a whole number of 32-bit words");
      } else {
        std::vector<uint32_t> words(bytes->size() / 4);
        std::memcpy(words.data(), bytes->data(), bytes->size());
        if (auto reflection = reflectSpirv(words, {path, 0, 0}, diagnostics))
          entries.push_back({path + " (" + stageName(reflection->stage) + ", " + reflection->entryPoint + ")",
                             sha256Hex(*bytes), path, bytes->size(), {}, std::move(*reflection)});
      }
    } else {
      readManifest(path, *bytes, entries, diagnostics);
    }
  }
  const bool failed = diagnostics.hasErrors();
  if (failed) {
    command.report(diagnostics);
    if (!parsed.has("json")) return kExitInputErrors;
    entries.clear();  // what a broken input says is not shown
  }
  if (parsed.has("json")) {
    // One shape for a manifest and for a .spv file, and for an input with errors: a list of blobs (then empty).
    nlohmann::ordered_json out = jsonOutput();
    out["file"] = path;
    out["blobs"] = nlohmann::ordered_json::array();
    for (const Titled& e : entries) {
      nlohmann::ordered_json usedBy = nlohmann::ordered_json::array();
      for (const VariantUse& use : e.usedBy) usedBy.push_back({{"pass", use.pass}, {"keywords", use.keywords}});
      out["blobs"].push_back({{"hash", e.hash},
                              {"file", e.file},
                              {"bytes", e.bytes},
                              {"stage", stageName(e.reflection.stage)},
                              {"entryPoint", e.reflection.entryPoint},
                              {"usedBy", usedBy},
                              {"reflection", manifest::reflectionJson(e.reflection)}});
    }
    out["diagnostics"] = diagnosticsJson(diagnostics);
    std::cout << jsonText(out, 2) << '\n';
    if (failed) return kExitInputErrors;
  } else {
    for (size_t i = 0; i < entries.size(); ++i) {
      if (i) std::cout << "\n";
      printTable(std::cout, entries[i]);
    }
  }
  return kExitSuccess;
}

}  // namespace prism::cli
