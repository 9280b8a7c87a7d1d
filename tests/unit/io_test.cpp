// Whole-file reads refuse what is not a regular file or is too large, without
// blocking; atomic writes report every failed write with its reason and clean
// up after runs that were killed.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "prism/io/atomic_file.h"
#include "prism/io/read_file.h"
#include "temp_dir.h"

namespace prism {
namespace {

namespace fs = std::filesystem;

std::string readError(const std::string& path, std::uintmax_t limit = kDefaultReadLimit) {
  DiagnosticList diagnostics;
  EXPECT_FALSE(readSourceFile(path, diagnostics, limit)) << path;
  if (diagnostics.size() != 1) return "(" + std::to_string(diagnostics.size()) + " diagnostics)";
  EXPECT_EQ(diagnostics.items()[0].location.file, path);
  return diagnostics.items()[0].message;
}

TEST(ReadFile, ReadsARegularFileWhole) {
  test::TempDir dir;
  const std::string path = dir.str() + "/a.txt";
  std::ofstream(path, std::ios::binary) << std::string("line\n\0binary", 12);
  DiagnosticList diagnostics;
  EXPECT_EQ(readSourceFile(path, diagnostics), std::string("line\n\0binary", 12));
  EXPECT_TRUE(diagnostics.empty());
}

// Unity's 5.4 built-in shaders (GIDebug/*.shader, CubeBlur.shader) start with one.
TEST(ReadFile, AByteOrderMarkIsDroppedOnlyAtTheStart) {
  EXPECT_EQ(withoutByteOrderMark("\xEF\xBB\xBFShader"), "Shader");
  EXPECT_EQ(withoutByteOrderMark("Shader\xEF\xBB\xBF"), "Shader\xEF\xBB\xBF");
  EXPECT_EQ(withoutByteOrderMark("\xEF\xBB"), "\xEF\xBB");
  EXPECT_EQ(withoutByteOrderMark(""), "");
}

TEST(ReadFile, RefusesWhatIsNotARegularFile) {
  test::TempDir dir;
  EXPECT_EQ(readError(dir.str() + "/missing.scene.json"), "cannot open file: No such file or directory");
  EXPECT_EQ(readError(dir.str()), "is a directory");
  EXPECT_EQ(readError("/dev/zero"), "is not a regular file");
  // A symbolic link is followed to what it names.
  fs::create_symlink("/dev/zero", dir.str() + "/zero.obj");
  EXPECT_EQ(readError(dir.str() + "/zero.obj"), "is not a regular file");
  // A FIFO with no writer would block a plain open forever.
  const std::string fifo = dir.str() + "/pipe.shader";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(readError(fifo), "is not a regular file");
}

TEST(ReadFile, RefusesFilesAboveTheLimit) {
  test::TempDir dir;
  const std::string path = dir.str() + "/big.json";
  std::ofstream(path) << std::string(101, 'x');
  EXPECT_EQ(readError(path, 100), "is larger than the limit of 100 bytes");
  DiagnosticList diagnostics;
  EXPECT_TRUE(readSourceFile(path, diagnostics, 101));
}

TEST(ReadFile, UnreadableFileSaysWhy) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
  test::TempDir dir;
  const std::string path = dir.str() + "/secret.shader";
  std::ofstream(path) << "x";
  fs::permissions(path, fs::perms::none);
  EXPECT_EQ(readError(path), "cannot open file: Permission denied");
}

// The message of the error writeFileAtomically reports at the file, "" when it succeeds.
std::string writeError(const std::string& path, const std::string& content) {
  DiagnosticList diagnostics;
  const bool written = writeFileAtomically(path, content, {path, 0, 0}, diagnostics);
  EXPECT_EQ(written, !diagnostics.hasErrors());
  return diagnostics.empty() ? "" : diagnostics.items()[0].message;
}

TEST(AtomicFile, FullDeviceIsAnErrorWithTheReason) {
  EXPECT_EQ(writeError("/dev/full", std::string(1 << 16, 'x')), "cannot write '/dev/full': No space left on device");
}

TEST(AtomicFile, MissingFolderIsAnErrorWithTheReason) {
  test::TempDir dir;
  const std::string path = dir.str() + "/no/such/folder/out.json";
  const std::string error = writeError(path, "{}");
  EXPECT_EQ(error.rfind("cannot create '" + path + ".tmp-", 0), 0u) << error;
  EXPECT_NE(error.find(": No such file or directory"), std::string::npos) << error;
}

// Writing into a FIFO that nobody reads fails at once instead of blocking; a
// folder in the output's place is named as such.
TEST(AtomicFile, FifoWithoutReaderAndFolderAreErrorsNotHangs) {
  test::TempDir dir;
  const std::string fifo = dir.str() + "/out.manifest.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  DiagnosticList diagnostics;
  EXPECT_FALSE(writeFileAtomically(fifo, "{}", {fifo, 0, 0}, diagnostics));
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics.items()[0].message, "cannot write '" + fifo + "': No such device or address");
  DiagnosticList folder;
  EXPECT_FALSE(writeFileAtomically(dir.str(), "{}", {dir.str(), 0, 0}, folder));
  ASSERT_EQ(folder.size(), 1u);
  EXPECT_EQ(folder.items()[0].message, "cannot write '" + dir.str() + "': is a directory");
}

// A pid that surely belongs to no process: a child that has been reaped.
pid_t endedProcess() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

TEST(AtomicFile, RemovesTemporaryFilesOfEndedRunsAndKeepsLiveOnes) {
  test::TempDir dir;
  const std::string target = dir.str() + "/shader.manifest.json";
  const std::string stale = target + ".tmp-" + std::to_string(endedProcess()) + "-0";
  const std::string live = target + ".tmp-" + std::to_string(getppid()) + "-3";
  const std::string other = dir.str() + "/notes.tmp-x";
  for (const std::string& f : {stale, live, other}) std::ofstream(f) << "partial";
  ASSERT_EQ(writeError(target, "{}"), "");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  std::ifstream in(target);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "{}");
}

}  // namespace
}  // namespace prism
