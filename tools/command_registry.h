// The `canyon` CLI's subcommands. Each cmd_*.cc file defines one Register*Command that adds a
// CLI11 subcommand and the function that runs it. Exit codes: 0 success, 1 the job failed,
// 2 bad input (unknown flag, missing file, malformed argument or file).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.h"

namespace canyon::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

class CommandRegistry {
 public:
  explicit CommandRegistry(CLI::App* root) : root_(root) {}
  CLI::App* root() { return root_; }
  // Adds a subcommand; `run` is called when it was given on the command line.
  CLI::App* Add(const std::string& name, const std::string& description, std::function<int()> run);
  // Adds a subcommand of a subcommand ("bench scene").
  CLI::App* AddTo(CLI::App* parent, const std::string& name, const std::string& description,
                  std::function<int()> run);
  const std::vector<Command>& commands() const { return commands_; }

 private:
  CLI::App* root_;
  std::vector<Command> commands_;
};

// Prints an error (one line) to stderr and returns its exit code.
int ReportError(const Error& e);
// Prints a warning line to stderr.
void Warn(const std::string& message);

// Registrars, one per cmd_*.cc.
// Keep one line per command; bench subcommands register under BenchApp().
void RegisterVersionCommand(CommandRegistry& r);
void RegisterDemoCommand(CommandRegistry& r);
void RegisterSimulateCommand(CommandRegistry& r);
void RegisterBenchGnssCommand(CommandRegistry& r);
void RegisterBenchCommand(CommandRegistry& r);
void RegisterBenchRinexCommand(CommandRegistry& r);
void RegisterAllanCommand(CommandRegistry& r);
void RegisterEstimateCommand(CommandRegistry& r);
void RegisterEvaluateCommand(CommandRegistry& r);
void RegisterUrbanNavCommand(CommandRegistry& r);
void RegisterCompareRealCommand(CommandRegistry& r);
void RegisterOracleCommand(CommandRegistry& r);
void RegisterBenchRtkCommand(CommandRegistry& r);
void RegisterSceneCommand(CommandRegistry& r);
void RegisterBenchSceneCommand(CommandRegistry& r);
void RegisterBenchEmbreeCommand(CommandRegistry& r);
void RegisterBenchLidarCommand(CommandRegistry& r);
void RegisterBenchLioCommand(CommandRegistry& r);
void RegisterLambdaCommand(CommandRegistry& r);
void RegisterBenchLambdaCommand(CommandRegistry& r);
void RegisterReportCommand(CommandRegistry& r);
void RegisterMonteCarloCommand(CommandRegistry& r);
void RegisterBenchMonteCarloCommand(CommandRegistry& r);
void RegisterStressCommand(CommandRegistry& r);
CLI::App* BenchApp();  // the `bench` parent (after RegisterBenchCommand)

}  // namespace canyon::cli
