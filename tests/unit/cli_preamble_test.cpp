// What every `prism` subcommand shares: --help, usage errors with one message
// shape and exit status 2, --diagnostics-format, -o/--output.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "commands/commands.h"
#include "run_command.h"

namespace prism::test {
namespace {

TEST(CliPreamble, EverySubcommandHasHelp) {
  ASSERT_FALSE(cli::subcommands().empty());
  for (const cli::Subcommand& command : cli::subcommands())
    for (const char* help : {"--help", "-h"}) {
      const auto r = runPrism({command.name, help});
      EXPECT_EQ(r.exitCode, 0) << command.name;
      EXPECT_EQ(r.out.find(std::string("usage: prism ") + command.name), 0u) << r.out;
      EXPECT_NE(r.out.find("--diagnostics-format FORMAT"), std::string::npos) << command.name;
      EXPECT_NE(r.out.find("-h, --help"), std::string::npos) << command.name;
      EXPECT_EQ(r.err, "") << command.name;
    }
}

TEST(CliPreamble, TheTopLevelUsageListsEverySubcommand) {
  const auto r = runPrism({"--help"});
  EXPECT_EQ(r.exitCode, 0);
  for (const cli::Subcommand& command : cli::subcommands())
    EXPECT_NE(r.out.find(std::string("\n  ") + command.name + " "), std::string::npos) << command.name;
}

// The same shape everywhere: "prism NAME: message", then where the usage is.
void expectUsageError(const std::vector<std::string>& args, const std::string& message) {
  const auto r = runPrism(args);
  EXPECT_EQ(r.exitCode, 2) << message;
  EXPECT_EQ(r.err, "prism " + args[0] + ": " + message + "\n(run 'prism " + args[0] + " --help' for usage)\n");
  EXPECT_EQ(r.out, "");
}

TEST(CliPreamble, AnUnknownOptionIsTheSameUsageErrorEverywhere) {
  for (const cli::Subcommand& command : cli::subcommands()) {
    expectUsageError({command.name, "--bogus"}, "unknown option '--bogus'");
    expectUsageError({command.name, "-Q"}, "unknown option '-Q'");
  }
}

TEST(CliPreamble, ABadDiagnosticsFormatIsTheSameUsageErrorEverywhere) {
  for (const cli::Subcommand& command : cli::subcommands()) {
    expectUsageError({command.name, "--diagnostics-format=xml"}, "--diagnostics-format is text or json, got 'xml'");
    expectUsageError({command.name, "--diagnostics-format"}, "option '--diagnostics-format' needs a value");
  }
}

TEST(CliPreamble, OutputIsGivenOnce) {
  for (const char* command : {"compile", "render", "embed", "collect", "validate"}) {
    expectUsageError({command, "-o", "a", "-o", "b", "x"}, "option '-o' given twice");
    expectUsageError({command, "-o", "a", "--output", "b", "x"}, "option '--output' given twice");
  }
  // Commands that write no file take no -o.
  for (const char* command : {"variants", "reflect"}) expectUsageError({command, "-o", "a", "x"}, "unknown option '-o'");
}

TEST(CliPreamble, ReflectReportsDiagnosticsAsJson) {
  const auto r = runPrism({"reflect", "--diagnostics-format=json", "no/such.manifest.json"});
  EXPECT_EQ(r.exitCode, 1);
  const auto j = nlohmann::json::parse(r.err);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["file"], "no/such.manifest.json");
  EXPECT_EQ(j[0]["message"], "cannot open file: No such file or directory");
}

}  // namespace
}  // namespace prism::test
