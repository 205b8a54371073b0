// canyon: the command-line front end. Parsing and wiring only; the work is in the libraries.
#include <iostream>

#include <CLI/CLI.hpp>

#include "tools/command_registry.h"

namespace {

// The deepest subcommand that was given (for printing its usage on errors).
CLI::App* DeepestParsed(CLI::App* app) {
  for (CLI::App* sub : app->get_subcommands()) {
    if (sub->parsed()) return DeepestParsed(sub);
  }
  return app;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"canyon: a simulation testbed for precise GNSS positioning in urban canyons"};
  app.name("canyon");
  app.require_subcommand(1);
  app.fallthrough(false);
  canyon::cli::CommandRegistry registry(&app);
  canyon::cli::RegisterVersionCommand(registry);
  canyon::cli::RegisterDemoCommand(registry);
  canyon::cli::RegisterSimulateCommand(registry);
  canyon::cli::RegisterBenchCommand(registry);  // before any bench subcommand
  canyon::cli::RegisterBenchGnssCommand(registry);
  canyon::cli::RegisterBenchEmbreeCommand(registry);
  canyon::cli::RegisterBenchLidarCommand(registry);
  canyon::cli::RegisterBenchLioCommand(registry);
  canyon::cli::RegisterBenchRinexCommand(registry);
  canyon::cli::RegisterAllanCommand(registry);
  canyon::cli::RegisterEstimateCommand(registry);
  canyon::cli::RegisterEvaluateCommand(registry);
  canyon::cli::RegisterUrbanNavCommand(registry);
  canyon::cli::RegisterCompareRealCommand(registry);
  canyon::cli::RegisterOracleCommand(registry);
  canyon::cli::RegisterBenchRtkCommand(registry);
  canyon::cli::RegisterSceneCommand(registry);
  canyon::cli::RegisterBenchSceneCommand(registry);
  canyon::cli::RegisterLambdaCommand(registry);
  canyon::cli::RegisterBenchLambdaCommand(registry);
  canyon::cli::RegisterReportCommand(registry);
  canyon::cli::RegisterMonteCarloCommand(registry);
  canyon::cli::RegisterBenchMonteCarloCommand(registry);
  canyon::cli::RegisterStressCommand(registry);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << DeepestParsed(&app)->help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    CLI::App* where = DeepestParsed(&app);
    std::cerr << "canyon: error: " << e.what() << "\n\n" << where->help();
    return 2;
  }
  // Run the deepest parsed command that has a runner.
  CLI::App* target = DeepestParsed(&app);
  for (const auto& cmd : registry.commands()) {
    if (cmd.app == target && cmd.run) {
      try {
        return cmd.run();
      } catch (const std::exception& e) {
        std::cerr << "canyon: error: internal failure: " << e.what() << "\n";
        return 1;
      }
    }
  }
  std::cerr << "canyon: error: '" << target->get_name() << "' needs a subcommand\n\n"
            << target->help();
  return 2;
}
