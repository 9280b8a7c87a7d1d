#include "prism/compiler/compile_pipeline.h"

#include <spirv_glsl.hpp>
#include <spirv_hlsl.hpp>
#include <spirv_msl.hpp>

#include <chrono>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <mutex>
#include <set>
#include <tuple>
#include <unordered_map>

#include "prism/io/atomic_file.h"
#include "prism/compiler/compile_cache.h"
#include "prism/manifest/content_hash.h"
#include "prism/compiler/glslang_frontend.h"
#include "prism/compiler/parallel.h"
#include "prism/compiler/shaderlab/parser.h"
#include "prism/compiler/variant_stripping.h"
#include "prism/manifest/manifest_writer.h"

namespace fs = std::filesystem;

namespace prism {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

const ShaderStage kStages[] = {ShaderStage::Vertex, ShaderStage::Fragment};

// What one pass needs from its pragmas: entry points and target.
struct PassProgram {
  std::string vertexEntry, fragmentEntry, target = "2.5";
  std::string text;  // chunks behind #line directives
};

std::optional<PassProgram> readPassProgram(const PassVariants& pass, DiagnosticList& diagnostics) {
  PassProgram program;
  for (const variants::Pragma& pragma : pass.pragmas) {
    const std::string argument = pragma.arguments.empty() ? "" : pragma.arguments[0].text;
    if (pragma.name == "vertex") program.vertexEntry = argument;
    if (pragma.name == "fragment") program.fragmentEntry = argument;
    if (pragma.name == "target") program.target = argument;
  }
  const SourceLocation& at = pass.pass->program->location;
  bool ok = true;
  if (program.vertexEntry.empty()) {
    diagnostics.error(at, "the program has no '#pragma vertex NAME'");
    ok = false;
  }
  if (program.fragmentEntry.empty()) {
    diagnostics.error(at, "the program has no '#pragma fragment NAME'");
    ok = false;
  }
  for (const shaderlab::SourceChunk& chunk : pass.pass->program->chunks) {
    program.text += "#line " + std::to_string(chunk.start.line) + " \"" + chunk.start.file + "\"\n";
    program.text += chunk.text + "\n";
  }
  return ok ? std::optional<PassProgram>(program) : std::nullopt;
}

// "3.0" -> "30", as Unity's SHADER_TARGET.
std::string shaderTargetNumber(const std::string& target) {
  std::string digits;
  for (char c : target)
    if (c >= '0' && c <= '9') digits += c;
  if (digits.size() == 1) digits += '0';
  return digits.empty() ? "25" : digits.substr(0, 2);
}

std::string upper(std::string text) {
  for (char& c : text)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return text;
}

std::string preambleFor(const PassVariants& pass, const PassProgram& program, const variants::VariantKey& key,
                        ShaderStage stage, const CompileOptions& options) {
  std::string text = "#define SHADER_API_VULKAN 1\n";
  text += "#define SHADER_TARGET " + shaderTargetNumber(program.target) + "\n";
  text += "#define UNITY_VERSION 540\n";
  if (options.colorSpace == ColorSpace::Gamma) text += "#define UNITY_COLORSPACE_GAMMA 1\n";
  if (options.halfPrecision) text += "#define PRISM_HALF_PRECISION 1\n";
  text += stage == ShaderStage::Vertex ? "#define SHADER_STAGE_VERTEX 1\n" : "#define SHADER_STAGE_FRAGMENT 1\n";
  if (const std::string* lightMode = shaderlab::findTag(pass.pass->tags, "LightMode"))
    text += "#define UNITY_PASS_" + upper(*lightMode) + " 1\n";
  const variants::VariantSet& set = pass.variants;
  const variants::StageMask mask = stage == ShaderStage::Vertex ? variants::StageMask::Vertex : variants::StageMask::Fragment;
  for (const std::string& keyword : key.forStage(set.space, mask).names(set.space))
    text += "#define " + keyword + " 1\n";
  return text;
}

std::string describePass(const PassVariants& pass) {
  std::string text = "pass #" + std::to_string(pass.index);
  if (!pass.pass->name.empty()) text += " '" + pass.pass->name + "'";
  if (const std::string* lightMode = shaderlab::findTag(pass.pass->tags, "LightMode"))
    text += " (LightMode " + *lightMode + ")";
  return text;
}

// One variant's stage, before dedupe.
struct StageJob {
  size_t pass = 0, variant = 0;
  ShaderStage stage = ShaderStage::Vertex;
  std::string preamble;
  std::optional<std::string> preprocessed;
  DiagnosticList diagnostics;
  size_t unique = 0;
};

// One distinct preprocessed program.
struct UniqueProgram {
  size_t firstJob = 0;
  size_t jobCount = 0;
  std::string key;
  std::optional<CompileCache::Entry> result;
  std::string hash;
  DiagnosticList diagnostics;
  double seconds = 0;
  bool cacheHit = false;
};

std::string cacheKey(const StageJob& job, const std::string& entry, const CompileOptions& options) {
  Sha256 h;
  h.field("prism " PRISM_VERSION).field(glslangVersion()).field(spirvToolsVersion());
  h.field(optimizationLevelName(options.optimize)).field(options.stripDebugInfo ? "strip" : "keep");
  if (options.halfPrecision) h.field("half");
  h.field(stageName(job.stage)).field(entry).field(*job.preprocessed);
  return h.finishHex();
}

std::optional<CompileCache::Entry> compileProgram(const std::string& preprocessed, ShaderStage stage,
                                                  const std::string& entry, const SourceLocation& at,
                                                  const CompileOptions& options, SourceFileCache& files,
                                                  DiagnosticList& diagnostics) {
  auto spirv = compileStage(preprocessed, stage, entry, at.file, files, diagnostics, options.halfPrecision);
  if (!spirv || diagnostics.hasErrors()) return std::nullopt;
  auto optimized = optimizeSpirv(*spirv, options.optimize, at, diagnostics);
  if (!optimized) return std::nullopt;
  // Reflect before stripping: the HLSL semantics live in decorations the strip removes.
  auto reflection = reflectSpirv(*optimized, at, diagnostics);
  if (!reflection) return std::nullopt;
  auto stripped = stripSpirv(*optimized, options.stripDebugInfo, at, diagnostics);
  if (!stripped || !validateSpirv(*stripped, at, diagnostics)) return std::nullopt;
  return CompileCache::Entry{std::move(*stripped), std::move(*reflection)};
}

std::string spirvBytes(const std::vector<uint32_t>& spirv) {
  return std::string(reinterpret_cast<const char*>(spirv.data()), spirv.size() * 4);
}

std::string descriptorSignature(const StageReflection& r) {
  std::string s;
  for (const UniformBuffer& b : r.uniformBuffers)
    s += "u" + std::to_string(b.set) + "." + std::to_string(b.binding) + ":" + std::to_string(b.size) + ";";
  for (const TextureBinding& t : r.textures)
    s += "t" + std::to_string(t.set) + "." + std::to_string(t.binding) + ":" + t.dimension + ":" + t.name + ";";
  return s;
}

// Copies `from` into `to`, dropping a diagnostic (and its notes) already
// reported: every variant of a pass tends to hit the same error.
void appendOnce(const DiagnosticList& from, std::set<std::tuple<std::string, int, int, std::string>>& seen,
                DiagnosticList& to, const Diagnostic* noteForFirst) {
  bool keeping = false;
  for (const Diagnostic& d : from) {
    if (d.severity != Severity::Note) {
      keeping = seen.emplace(d.location.file, d.location.line, d.location.column, d.message).second;
      if (keeping) {
        to.add(d);
        // Where it happened, once: after the first new error of this program.
        if (noteForFirst && d.severity == Severity::Error) {
          to.add(*noteForFirst);
          noteForFirst = nullptr;
        }
      }
    } else if (keeping) {
      to.add(d);
    }
  }
}

std::optional<std::string> crossCompile(const std::vector<uint32_t>& spirv, const std::string& language,
                                        std::string& error) {
  try {
    if (language == "glsl") {
      spirv_cross::CompilerGLSL compiler(spirv);
      spirv_cross::CompilerGLSL::Options o;
      o.version = 450;
      o.es = false;
      o.vulkan_semantics = true;
      compiler.set_common_options(o);
      return compiler.compile();
    }
    if (language == "msl") {
      spirv_cross::CompilerMSL compiler(spirv);
      return compiler.compile();
    }
    spirv_cross::CompilerHLSL compiler(spirv);
    spirv_cross::CompilerHLSL::Options o;
    o.shader_model = 50;
    compiler.set_hlsl_options(o);
    return compiler.compile();
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
}

// Everything besides the files read that decides a build's outputs.
std::string buildOptionsKey(const std::string& path, const CompileOptions& options, const std::string& outputDirectory) {
  Sha256 h;
  h.field("prism " PRISM_VERSION).field(glslangVersion()).field(spirvToolsVersion());
  h.field(path).field(fs::absolute(outputDirectory).lexically_normal().string());
  h.field(optimizationLevelName(options.optimize)).field(options.stripDebugInfo ? "strip" : "keep");
  h.field(options.colorSpace == ColorSpace::Gamma ? "gamma" : "linear");
  if (options.halfPrecision) h.field("half");
  for (const std::string& language : options.emit) h.field("emit " + language);
  for (const std::string& dir : options.includes.includeDirs) h.field("-I " + dir);
  h.field(options.includes.shaderlibDir).field(std::to_string(options.expansion.maxVariants));
  if (options.keepOnly) h.field("keep only").field(collectionJson(*options.keepOnly).dump());
  const variants::ShortcutTable& shortcuts = options.shortcuts ? *options.shortcuts : variants::ShortcutTable::builtin();
  for (const variants::Shortcut& s : shortcuts.shortcuts()) {
    h.field(s.name);
    for (const auto& set : s.sets)
      for (const std::string& keyword : set) h.field(keyword);
  }
  return h.finishHex();
}

std::string fileSha(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "missing";
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return sha256Hex(buffer.str());
}

// Steps 1-2, and stripping to CompileOptions::keepOnly.
bool parseAndExpand(const std::string& path, const CompileOptions& options, SourceFileCache& files, CompiledShader& out,
                    std::vector<std::optional<PassProgram>>& programs, DiagnosticList& diagnostics) {
  std::shared_ptr<const std::string> text = files.read(path);
  if (!text) {
    diagnostics.error({path, 0, 0}, "cannot open file");
    return false;
  }
  auto shader = shaderlab::parseShaderLab(*text, path, diagnostics);
  if (!shader || diagnostics.hasErrors()) return false;
  out.ast = std::make_unique<shaderlab::Shader>(std::move(*shader));
  const IncludeContext includes{options.includes, files, false};
  const variants::ShortcutTable& shortcuts = options.shortcuts ? *options.shortcuts : variants::ShortcutTable::builtin();
  // With a collection, a pass too large to expand builds only what is collected for it.
  variants::ExpansionOptions expansion = options.expansion;
  std::map<size_t, std::vector<std::vector<std::string>>> wanted;
  const CollectedShader* collected = options.keepOnly ? options.keepOnly->find(out.ast->name) : nullptr;
  if (collected && !collected->allVariants) {
    for (const CollectedVariant& v : collected->variants) wanted[v.pass].push_back(v.keywords);
    expansion.onlyFor = [&](size_t pass) -> const std::vector<std::vector<std::string>>* {
      static const std::vector<std::vector<std::string>> none;
      auto it = wanted.find(pass);
      return it == wanted.end() ? &none : &it->second;
    };
  }
  out.passes = expandShaderVariants(*out.ast, shortcuts, expansion, diagnostics, &includes);
  if (diagnostics.hasErrors()) return false;
  if (options.keepOnly)
    out.stats.strippedVariants = stripVariants(out.passes, out.ast->name, path, *options.keepOnly, diagnostics).stripped;

  programs.assign(out.passes.size(), std::nullopt);
  for (size_t p = 0; p < out.passes.size(); ++p)
    if (out.passes[p].pass->program) programs[p] = readPassProgram(out.passes[p], diagnostics);
  return !diagnostics.hasErrors();
}

// A manifest pass without its variants, copied from the syntax tree.
manifest::Pass manifestPass(const PassVariants& pass, const std::optional<PassProgram>& program) {
  manifest::Pass entry;
  entry.index = pass.index;
  entry.subShader = pass.subShader;
  entry.name = pass.pass->name;
  if (const std::string* lightMode = shaderlab::findTag(pass.pass->tags, "LightMode")) entry.lightMode = *lightMode;
  entry.tags = pass.pass->tags;
  entry.renderState = pass.pass->state;
  entry.strippedVariants = pass.strippedVariants;
  if (!program) return entry;
  entry.vertexEntry = program->vertexEntry;
  entry.fragmentEntry = program->fragmentEntry;
  entry.target = program->target;
  entry.keywordSpace.space = pass.variants.space;
  entry.keywordSpace.declarations = pass.variants.declarations;
  return entry;
}

void describeManifest(const std::string& path, const CompileOptions& options, CompiledShader& out) {
  auto& manifest = out.manifest;
  manifest.shader = out.ast->name;
  manifest.source = path;
  manifest.properties.assign(out.ast->properties.begin(), out.ast->properties.end());
  manifest.options = {optimizationLevelName(options.optimize), options.stripDebugInfo,
                      options.colorSpace == ColorSpace::Gamma ? "gamma" : "linear", options.halfPrecision};
}

}  // namespace

std::optional<CompiledShader> compileShader(const std::string& path, const CompileOptions& options,
                                            DiagnosticList& diagnostics) {
  const Clock::time_point start = Clock::now();
  const unsigned jobs = options.jobs ? options.jobs : defaultJobCount();
  CompiledShader out;
  SourceFileCache files;
  std::vector<std::optional<PassProgram>> programs;
  if (!parseAndExpand(path, options, files, out, programs, diagnostics)) return std::nullopt;

  // 3. Defines and preprocessing per variant and stage.
  std::vector<StageJob> stageJobs;
  for (size_t p = 0; p < out.passes.size(); ++p) {
    if (!programs[p]) continue;
    const auto& variants = out.passes[p].variants.variants;
    for (size_t v = 0; v < variants.size(); ++v)
      for (ShaderStage stage : kStages) {
        StageJob job;
        job.pass = p;
        job.variant = v;
        job.stage = stage;
        job.preamble = preambleFor(out.passes[p], *programs[p], variants[v], stage, options);
        stageJobs.push_back(std::move(job));
      }
  }
  parallelFor(stageJobs.size(), jobs, [&](size_t i) {
    StageJob& job = stageJobs[i];
    const PassProgram& program = *programs[job.pass];
    const StageSource source{job.stage,
                             job.stage == ShaderStage::Vertex ? program.vertexEntry : program.fragmentEntry,
                             program.text, job.preamble, path};
    job.preprocessed = preprocessStage(source, options.includes, files, job.diagnostics);
  });

  // 4. Dedupe identical preprocessed programs, in job order (deterministic).
  std::vector<UniqueProgram> unique;
  {
    std::unordered_map<std::string, size_t> byText;
    std::set<std::tuple<std::string, int, int, std::string>> seen;
    for (size_t i = 0; i < stageJobs.size(); ++i) {
      StageJob& job = stageJobs[i];
      const PassVariants& pass = out.passes[job.pass];
      const Diagnostic note{Severity::Note, pass.pass->program->location,
                            "in the " + std::string(stageName(job.stage)) + " stage of " + describePass(pass) +
                                ", variant " +
                                variants::describeVariant(pass.variants.variants[job.variant], pass.variants.space)};
      appendOnce(job.diagnostics, seen, diagnostics, &note);
      if (!job.preprocessed) continue;
      const PassProgram& program = *programs[job.pass];
      const std::string& entry = job.stage == ShaderStage::Vertex ? program.vertexEntry : program.fragmentEntry;
      const std::string key = cacheKey(job, entry, options);
      auto [it, added] = byText.emplace(key, unique.size());
      if (added) {
        UniqueProgram u;
        u.firstJob = i;
        u.key = key;
        unique.push_back(std::move(u));
      }
      job.unique = it->second;
      ++unique[it->second].jobCount;
    }
  }
  if (diagnostics.hasErrors()) return std::nullopt;

  // 5. Compile each unique program once, from the cache when possible.
  std::optional<CompileCache> cache;
  if (options.cacheDirectory) cache.emplace(*options.cacheDirectory);
  std::mutex progressMutex;
  size_t done = 0;
  parallelFor(unique.size(), jobs, [&](size_t u) {
    UniqueProgram& program = unique[u];
    const StageJob& job = stageJobs[program.firstJob];
    const PassVariants& pass = out.passes[job.pass];
    const PassProgram& passProgram = *programs[job.pass];
    const Clock::time_point compileStart = Clock::now();
    if (cache) program.result = cache->load(program.key);
    program.cacheHit = program.result.has_value();
    if (!program.result) {
      const std::string& entry = job.stage == ShaderStage::Vertex ? passProgram.vertexEntry : passProgram.fragmentEntry;
      program.result = compileProgram(*job.preprocessed, job.stage, entry, pass.pass->program->location, options,
                                      files, program.diagnostics);
      if (program.result && cache) cache->store(program.key, *program.result);
    }
    program.seconds = secondsSince(compileStart);
    if (program.result) program.hash = sha256Hex(spirvBytes(program.result->spirv));
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      options.progress(++done, unique.size());
    }
  });
  {
    std::set<std::tuple<std::string, int, int, std::string>> seen;
    for (const UniqueProgram& program : unique) {
      const StageJob& job = stageJobs[program.firstJob];
      const PassVariants& pass = out.passes[job.pass];
      std::string variantText = variants::describeVariant(pass.variants.variants[job.variant], pass.variants.space);
      if (program.jobCount > 1) variantText += " (and " + std::to_string(program.jobCount - 1) + " more)";
      const Diagnostic note{Severity::Note, pass.pass->program->location,
                            "in the " + std::string(stageName(job.stage)) + " stage of " + describePass(pass) +
                                ", variant " + variantText};
      appendOnce(program.diagnostics, seen, diagnostics, &note);
    }
  }
  if (diagnostics.hasErrors()) return std::nullopt;

  // 6. Blobs, stage interfaces, descriptor layouts, manifest.
  auto& manifest = out.manifest;
  describeManifest(path, options, out);
  for (const UniqueProgram& program : unique) {
    if (out.blobs.count(program.hash)) continue;
    out.blobs[program.hash] = program.result->spirv;
    manifest.blobs[program.hash] = {program.result->spirv.size() * 4, program.result->reflection};
  }
  std::vector<const StageJob*> jobOf(stageJobs.size());
  size_t nextJob = 0;
  for (size_t p = 0; p < out.passes.size(); ++p) {
    const PassVariants& pass = out.passes[p];
    auto entry = manifestPass(pass, programs[p]);
    if (!programs[p]) {
      manifest.passes.push_back(std::move(entry));
      continue;
    }
    std::set<std::string> layouts;
    for (size_t v = 0; v < pass.variants.variants.size(); ++v) {
      const UniqueProgram& vertex = unique[stageJobs[nextJob++].unique];
      const UniqueProgram& fragment = unique[stageJobs[nextJob++].unique];
      const std::string keywords = variants::describeVariant(pass.variants.variants[v], pass.variants.space);
      for (const std::string& problem :
           stageInterfaceMismatches(vertex.result->reflection, fragment.result->reflection)) {
        diagnostics.error(pass.pass->program->location, problem);
        diagnostics.note(pass.pass->program->location, "in " + describePass(pass) + ", variant " + keywords);
      }
      layouts.insert(descriptorSignature(vertex.result->reflection) + "|" +
                     descriptorSignature(fragment.result->reflection));
      entry.keywordSpace.variants.push_back(pass.variants.variants[v]);
      entry.variants.push_back({pass.variants.variants[v].names(pass.variants.space), vertex.hash, fragment.hash});
    }
    entry.descriptorLayouts = layouts.size();
    if (layouts.size() > 1 && options.noteDescriptorLayouts)
      diagnostics.note(pass.pass->program->location,
                       describePass(pass) + ": its variants need " + std::to_string(layouts.size()) +
                           " different descriptor layouts");
    out.stats.variants += pass.variants.variants.size();
    manifest.passes.push_back(std::move(entry));
  }
  if (diagnostics.hasErrors()) return std::nullopt;

  // 7. Cross-compiled sources beside the SPIR-V.
  for (const std::string& language : options.emit) {
    for (const auto& [hash, spirv] : out.blobs) {
      std::string error;
      if (auto source = crossCompile(spirv, language, error))
        out.extraFiles["blobs/" + hash + "." + language] = *source;
      else
        diagnostics.error({path, 0, 0}, "SPIRV-Cross could not emit " + language + " for blob " + hash + ": " + error);
    }
  }
  if (diagnostics.hasErrors()) return std::nullopt;

  out.stats.stagePrograms = stageJobs.size();
  out.stats.uniqueStagePrograms = unique.size();
  for (const UniqueProgram& program : unique) {
    out.stats.compiled += program.cacheHit ? 0 : 1;
    out.stats.cacheHits += program.cacheHit ? 1 : 0;
    out.stats.compileSeconds += program.cacheHit ? 0 : program.seconds;
  }
  out.stats.corruptCacheEntries = cache ? cache->corruptEntriesFound() : 0;
  out.stats.blobs = out.blobs.size();
  for (const auto& [hash, spirv] : out.blobs) out.stats.bytes += spirv.size() * 4;
  out.dependencies = files.filesRead();
  out.dependencies.insert(options.keepOnlyFiles.begin(), options.keepOnlyFiles.end());
  out.stats.seconds = secondsSince(start);
  return out;
}

std::optional<CompiledShader> expandShaderFile(const std::string& path, const CompileOptions& options,
                                               DiagnosticList& diagnostics) {
  CompiledShader out;
  SourceFileCache files;
  std::vector<std::optional<PassProgram>> programs;
  if (!parseAndExpand(path, options, files, out, programs, diagnostics)) return std::nullopt;
  describeManifest(path, options, out);
  for (size_t p = 0; p < out.passes.size(); ++p) {
    manifest::Pass entry = manifestPass(out.passes[p], programs[p]);
    if (programs[p])
      for (const variants::VariantKey& key : out.passes[p].variants.variants) {
        entry.keywordSpace.variants.push_back(key);
        entry.variants.push_back({key.names(out.passes[p].variants.space), "", ""});
      }
    out.manifest.passes.push_back(std::move(entry));
  }
  out.dependencies = files.filesRead();
  out.dependencies.insert(options.keepOnlyFiles.begin(), options.keepOnlyFiles.end());
  return out;
}

bool writeCompiledShader(const CompiledShader& shader, const std::string& outputDirectory,
                         DiagnosticList& diagnostics) {
  std::error_code error;
  fs::create_directories(fs::path(outputDirectory) / "blobs", error);
  if (error) {
    diagnostics.error({outputDirectory, 0, 0}, "cannot create output folder: " + error.message());
    return false;
  }
  auto write = [&](const std::string& relative, std::string_view content) {
    std::string why;
    if (writeFileAtomically((fs::path(outputDirectory) / relative).string(), content, why)) return true;
    diagnostics.error({outputDirectory, 0, 0}, why);
    return false;
  };
  for (const auto& [hash, spirv] : shader.blobs)
    if (!write(manifest::blobFileName(hash), spirvBytes(spirv))) return false;
  for (const auto& [relative, text] : shader.extraFiles)
    if (!write(relative, text)) return false;
  // The manifest goes last: once it is there, everything it names is too.
  return write(manifestFileName(shader.manifest.source), manifest::manifestText(shader.manifest));
}

std::optional<BuildResult> buildShader(const std::string& path, const CompileOptions& options,
                                       const std::string& outputDirectory, DiagnosticList& diagnostics) {
  const Clock::time_point start = Clock::now();
  const std::string manifestPath = (fs::path(outputDirectory) / manifestFileName(path)).string();
  std::string stampPath;
  if (options.cacheDirectory) {
    stampPath = *options.cacheDirectory + "/stamps/" + buildOptionsKey(path, options, outputDirectory) + ".json";
    try {
      std::ifstream in(stampPath);
      if (in) {
        const nlohmann::json stamp = nlohmann::json::parse(in);
        bool current = true;
        BuildResult result;
        for (const auto& [file, sha] : stamp.at("inputs").items()) {
          current = current && fileSha(file) == sha.get<std::string>();
          result.dependencies.insert(file);
        }
        for (const auto& [file, sha] : stamp.at("outputs").items())
          current = current && fileSha((fs::path(outputDirectory) / file).string()) == sha.get<std::string>();
        if (current) {
          result.upToDate = true;
          result.stats.seconds = secondsSince(start);
          return result;
        }
      }
    } catch (const std::exception&) {
      // an unreadable stamp only means a full build
    }
  }
  auto compiled = compileShader(path, options, diagnostics);
  if (!compiled || !writeCompiledShader(*compiled, outputDirectory, diagnostics)) return std::nullopt;
  BuildResult result;
  result.stats = compiled->stats;
  result.dependencies = compiled->dependencies;
  if (!stampPath.empty()) {
    nlohmann::ordered_json stamp;
    nlohmann::ordered_json inputs = nlohmann::ordered_json::object();
    for (const std::string& file : compiled->dependencies) inputs[file] = fileSha(file);
    stamp["inputs"] = inputs;
    // Every output with its hash: an edited or deleted output means a rebuild.
    nlohmann::ordered_json outputs = nlohmann::ordered_json::object();
    outputs[manifestFileName(path)] = fileSha(manifestPath);
    for (const auto& [hash, spirv] : compiled->blobs) outputs[manifest::blobFileName(hash)] = hash;
    for (const auto& [file, text] : compiled->extraFiles) outputs[file] = sha256Hex(text);
    stamp["outputs"] = outputs;
    std::error_code ignored;
    fs::create_directories(fs::path(stampPath).parent_path(), ignored);
    std::string error;
    writeFileAtomically(stampPath, stamp.dump(1), error);  // best effort, like the cache
  }
  result.stats.seconds = secondsSince(start);
  return result;
}

}  // namespace prism
