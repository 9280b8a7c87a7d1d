#include "build_graph.h"

#include <memory>
#include <mutex>
#include <unordered_map>

#include "prism/compiler/build_trace.h"
#include "prism/compiler/task_pool.h"

namespace prism {
namespace {

// Which task a free thread takes first. Preparing outranks compiling, so that
// every shader's programs are known early and the pool never runs dry;
// finishing outranks both, so that a shader whose programs are done is
// written while others compile rather than at the end.
enum Priority : int { kCompile = 0, kPreprocess = 1, kParse = 2, kFinish = 3 };

// A program of the build, shared by every shader whose dedupe found its key.
struct ProgramSlot {
  ShaderInFlight* compiledFor = nullptr;  // the shader whose text and files compile it
  size_t unique = 0;                      // its index in that shader's programs
  size_t firstShader = 0;                 // the first shader, in the order given, that has it
  bool done = false;
  pipeline::CompiledProgram result;
  DiagnosticList problems;
  std::vector<size_t> waiting;  // shaders to tell when it is done
};

class BuildGraph {
 public:
  BuildGraph(const std::vector<std::string>& paths, const std::vector<DiagnosticList*>& diagnostics,
             const CompileOptions& options, unsigned threads, const BuildGraphSteps& steps)
      : options_(options), steps_(steps), pool_(threads), state_(paths.size()) {
    if (options.cacheDirectory) cache_.emplace(*options.cacheDirectory);
    for (size_t i = 0; i < paths.size(); ++i) {
      shaders_.push_back(std::make_unique<ShaderInFlight>());
      shaders_[i]->path = paths[i];
      shaders_[i]->diagnostics = diagnostics[i];
    }
  }

  void run() {
    for (size_t i = 0; i < shaders_.size(); ++i) pool_.submit(kParse, [this, i] { parse(i); });
    pool_.run();
  }

 private:
  // Per shader, guarded by mutex_.
  struct State {
    bool programsKnown = false;  // deduplicated, or failed, or needed no build
    bool finishQueued = false;
    size_t programsLeft = 0;
    std::vector<const ProgramSlot*> slots;  // per unique program
  };

  void parse(size_t i) {
    ShaderInFlight& s = *shaders_[i];
    s.start = std::chrono::steady_clock::now();
    if (!steps_.begin(i)) return programsKnown(i);
    {
      TraceSpan span(options_.trace, "parse and expand", s.path);
      s.shader = pipeline::parseAndExpand(s.path, options_, s.files, *s.diagnostics);
      if (!s.shader) return programsKnown(i);
      s.jobs = pipeline::planStageJobs(*s.shader, options_);
      s.preprocessInputs.emplace(pipeline::PreprocessInputs{*s.shader, s.jobs, s.path, options_.includes, 1});
      s.preprocessing.emplace(*s.preprocessInputs, s.files, *s.diagnostics);
    }
    if (s.diagnostics->hasErrors()) return programsKnown(i);
    s.textsPreprocessed = s.preprocessing->textsPreprocessed();
    const size_t groups = s.preprocessing->groupCount();
    if (groups == 0) return dedupe(i);
    s.groupsLeft = groups;
    for (size_t g = 0; g < groups; ++g) pool_.submit(kPreprocess, [this, i, g] { preprocess(i, g); });
  }

  void preprocess(size_t i, size_t group) {
    ShaderInFlight& s = *shaders_[i];
    {
      TraceSpan span(options_.trace, "preprocess", s.path);
      s.preprocessing->run(group);
    }
    // The last group's thread goes on with the shader.
    if (--s.groupsLeft == 0) dedupe(i);
  }

  void dedupe(size_t i) {
    ShaderInFlight& s = *shaders_[i];
    {
      TraceSpan span(options_.trace, "dedupe", s.path);
      s.preprocessed = s.preprocessing->finish(*s.diagnostics);
      s.preprocessing.reset();
      if (s.diagnostics->hasErrors()) return programsKnown(i);
      s.deduped = pipeline::dedupePrograms(*s.shader, s.jobs, s.preprocessed, options_);
      // Only each program's first job's text is compiled (or quoted in a
      // message): the others go, so that a build of many shaders holds one text per program.
      std::vector<bool> needed(s.jobs.size(), false);
      for (const pipeline::UniqueProgram& program : s.deduped.programs) needed[program.firstJob] = true;
      for (size_t job = 0; job < needed.size(); ++job)
        if (!needed[job]) s.preprocessed[job].reset();
      s.inputs.emplace(pipeline::CompileProgramsInputs{*s.shader, s.jobs, s.preprocessed, s.deduped, 1});
    }
    std::lock_guard<std::mutex> lock(mutex_);
    State& state = state_[i];
    for (size_t u = 0; u < s.deduped.programs.size(); ++u) {
      const auto [it, added] = slotByKey_.emplace(s.deduped.programs[u].key, slots_.size());
      if (added) {
        auto slot = std::make_unique<ProgramSlot>();
        slot->compiledFor = &s;
        slot->unique = u;
        slot->firstShader = i;
        ProgramSlot* compiled = slot.get();
        slots_.push_back(std::move(slot));
        pool_.submit(kCompile, [this, compiled] { compile(*compiled); });
      }
      ProgramSlot& slot = *slots_[it->second];
      slot.firstShader = std::min(slot.firstShader, i);
      state.slots.push_back(&slot);
      if (!slot.done) {
        slot.waiting.push_back(i);
        ++state.programsLeft;
      }
    }
    markProgramsKnown(i);
  }

  void compile(ProgramSlot& slot) {
    ShaderInFlight& s = *slot.compiledFor;
    {
      TraceSpan span(options_.trace, "program", s.path);
      slot.result =
          pipeline::obtainProgram(*s.inputs, slot.unique, options_, cache_ ? &*cache_ : nullptr, s.files, slot.problems);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    slot.done = true;
    ++programsDone_;
    if (options_.progress) options_.progress(programsDone_, slots_.size());
    for (size_t waiting : slot.waiting) {
      --state_[waiting].programsLeft;
      finishIfReady(waiting);
    }
    slot.waiting.clear();
  }

  void programsKnown(size_t i) {
    std::lock_guard<std::mutex> lock(mutex_);
    markProgramsKnown(i);
  }

  // Under mutex_. Shader i's programs are known: it, and those after it whose
  // first-shader counts waited on it, may be finished.
  void markProgramsKnown(size_t i) {
    state_[i].programsKnown = true;
    const size_t before = knownPrefix_;
    while (knownPrefix_ < state_.size() && state_[knownPrefix_].programsKnown) ++knownPrefix_;
    for (size_t k = before; k < knownPrefix_; ++k) finishIfReady(k);
    finishIfReady(i);
  }

  // Under mutex_.
  void finishIfReady(size_t i) {
    State& state = state_[i];
    if (state.finishQueued || !state.programsKnown || state.programsLeft > 0 || knownPrefix_ <= i) return;
    if (!shaders_[i]->inputs) return;  // failed, or needed no build
    state.finishQueued = true;
    pool_.submit(kFinish, [this, i] { finish(i); });
  }

  void finish(size_t i) {
    ShaderInFlight& s = *shaders_[i];
    std::vector<const ProgramSlot*> slots;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      slots = state_[i].slots;
    }
    pipeline::CompiledPrograms compiled;
    std::vector<DiagnosticList> problems(slots.size());
    compiled.programs.resize(slots.size());
    for (size_t u = 0; u < slots.size(); ++u) {
      const ProgramSlot& slot = *slots[u];
      pipeline::CompiledProgram& program = compiled.programs[u];
      program = slot.result;
      problems[u] = slot.problems;
      const bool first = slot.firstShader == i;
      // Compiled for an earlier shader of this build: as good as a cache hit here.
      if (!first && !program.otherShard) {
        program.cacheHit = true;
        program.remoteHit = false;
      }
      if (first && program.corruptEntry) ++compiled.corruptCacheEntries;
    }
    pipeline::reportProgramProblems(*s.inputs, problems, *s.diagnostics);
    steps_.finish(i, s, compiled);
    // What it held is written: free it before the build ends.
    shaders_[i].reset();
  }

  const CompileOptions& options_;
  const BuildGraphSteps& steps_;
  TaskPool pool_;
  std::optional<CompileCache> cache_;
  std::vector<std::unique_ptr<ShaderInFlight>> shaders_;

  std::mutex mutex_;
  std::vector<State> state_;
  std::vector<std::unique_ptr<ProgramSlot>> slots_;
  std::unordered_map<std::string, size_t> slotByKey_;
  size_t knownPrefix_ = 0;  // the programs of shaders 0..knownPrefix_-1 are all known
  size_t programsDone_ = 0;
};

}  // namespace

void runBuildGraph(const std::vector<std::string>& paths, const std::vector<DiagnosticList*>& diagnostics,
                   const CompileOptions& options, unsigned threads, const BuildGraphSteps& steps) {
  BuildGraph graph(paths, diagnostics, options, threads, steps);
  graph.run();
}

}  // namespace prism
