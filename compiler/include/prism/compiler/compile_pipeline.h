#pragma once
// `prism compile`: every variant of every pass to validated SPIR-V with
// reflection and a manifest. compileShader runs these steps in order, each in
// its own file under prism/compiler/pipeline/ with its inputs and outputs as
// structs, and stops after the first step that reports an error:
//
//   parseAndExpand       parse, expand each pass's variants (pragmas of #included
//                        files counted), strip to a collection, read each program
//   planStageJobs        one job per variant and stage, with Unity's predefined
//                        macros (unity_defines.h)
//   preprocessStages     glslang's preprocessor, in parallel
//   dedupePrograms       identical preprocessed text per stage is one program
//   compilePrograms      per unique program: cache, else compile, optimize,
//                        reflect, strip, validate (in parallel)
//   linkStages           pair each variant's stages by key, check the stage
//                        interface, count descriptor layouts
//   collectBlobs         identical SPIR-V is one blob
//   assembleManifest     the manifest model
//   emitSources          optionally SPIRV-Cross GLSL / MSL / HLSL per blob
//
// Output never depends on the number of threads. CompileOptions::trace
// records each step's time (build_trace.h). With CompileOptions::shard,
// compileShader stops after compilePrograms: this shard's programs are in
// the caches, and a run without --shard writes the manifest from them.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "prism/compiler/compile_options.h"
#include "prism/manifest/manifest.h"
#include "prism/manifest/manifest_files.h"
#include "prism/compiler/shader_variants.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism {

struct CompileStats {
  size_t variants = 0;
  size_t strippedVariants = 0;     // left out by CompileOptions::keepOnly
  size_t stagePrograms = 0;        // variants x stages
  size_t uniqueStagePrograms = 0;  // after dedupe of preprocessed text
  size_t preprocessed = 0;         // stage texts glslang preprocessed (jobs with the same defines share one)
  size_t compiled = 0;
  size_t cacheHits = 0;            // local or remote
  size_t remoteHits = 0;           // of cacheHits, from the remote cache
  size_t shardPrograms = 0;        // unique programs this process was to build (all without --shard)
  size_t corruptCacheEntries = 0;
  size_t blobs = 0;
  uint64_t bytes = 0;  // of all blobs
  double seconds = 0;
  double compileSeconds = 0;  // single-thread time of the unique compiles, summed
};

struct CompiledShader {
  std::unique_ptr<shaderlab::Shader> ast;  // `passes` point into it
  std::vector<PassVariants> passes;
  manifest::Manifest manifest;
  std::map<std::string, std::vector<uint32_t>> blobs;  // by hash
  std::map<std::string, std::string> extraFiles;       // "blobs/<hash>.glsl" -> text
  std::map<std::string, std::string> blobKeys;         // blob hash -> the cache key of a program that gave it
  std::set<std::string> dependencies;                  // the .shader file and every file it includes
  CompileStats stats;
};

std::optional<CompiledShader> compileShader(const std::string& path, const CompileOptions& options,
                                            DiagnosticList& diagnostics);

// parseAndExpand only: the manifest's passes, render state and keyword spaces,
// with variants that name no blob. What the runtime needs to choose
// variants (`prism collect`) without compiling anything.
std::optional<CompiledShader> expandShaderFile(const std::string& path, const CompileOptions& options,
                                               DiagnosticList& diagnostics);

// Writes blobs, extra files and, last, the manifest, each atomically.
bool writeCompiledShader(const CompiledShader& shader, const std::string& outputDirectory,
                         DiagnosticList& diagnostics);

struct BuildResult {
  CompileStats stats;
  bool upToDate = false;                // nothing needed doing
  bool fromRecord = false;              // written from the build record (build_record.h): nothing preprocessed
  std::set<std::string> dependencies;   // the .shader file and every file it includes
};

// compileShader + writeCompiledShader, skipped when the outputs in
// `outputDirectory` are already those of these inputs: with a cache, a stamp
// records the SHA-256 of every file the last build read and of the manifest it
// wrote; when all still match, the build is a no-op. Without a current stamp,
// a current build record (build_record.h) writes the outputs from the cache
// without preprocessing. (A new file that would shadow an include on the
// search path is not noticed; use --no-cache.)
// One shader's part of buildShaders: its result, or nullopt with its errors.
struct ShaderBuild {
  std::string path;
  std::optional<BuildResult> result;
  DiagnosticList diagnostics;
};

// buildShader for many shaders as one job: the steps of all of them run on
// one pool of threads, each as soon as its inputs are ready (build_graph.h in
// compiler/src), so that one shader's programs compile while the next is
// still being preprocessed and the pool never drains between shaders; a
// program two shaders share is compiled once. With --shard nothing is written
// and no stamp or record is read or written: the programs go into the caches.
std::vector<ShaderBuild> buildShaders(const std::vector<std::string>& paths, const CompileOptions& options,
                                      const std::string& outputDirectory);

// buildShaders for one shader.
std::optional<BuildResult> buildShader(const std::string& path, const CompileOptions& options,
                                       const std::string& outputDirectory, DiagnosticList& diagnostics);

}  // namespace prism
