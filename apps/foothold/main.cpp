// foothold: the command-line tool. It parses the subcommand and its options,
// runs it, and turns library errors into a one-line message and an exit code
// (see cli_support.hpp).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/error.hpp"

int main(int argc, char** argv) {
  using namespace foothold::cli;
  CLI::App app{
      "foothold: learned, map-based foothold selection for walking robots.\n"
      "Units are SI (m, rad, s) unless an option's name says otherwise (e.g. --yaw-deg)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "foothold " FOOTHOLD_VERSION);
  addTerrainCommand(app);
  addScanCommand(app);
  addFeaturesCommand(app);
  addLearnCommand(app);
  addPredictCommand(app);
  addScoreCommand(app);
  addWalkCommand(app);
  addCollectCommand(app);
  addMergeCommand(app);
  addEvaluateCommand(app);
  addScenarioCommand(app);
  addGauntletCommand(app);
  addTrainCommand(app);
  addReproduceCommand(app);
  addViewCommand(app);
  addRenderCommand(app);
  requireFiniteNumbers(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // The one contract for bad input: exit 2 and "foothold: error: ...".
    std::cerr << "foothold: error: " << e.what() << "\nRun with --help for more information.\n";
    return kExitBadInput;
  } catch (const foothold::InputError& e) {
    std::cerr << "foothold: error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const foothold::SimulationError& e) {
    std::cerr << "foothold: simulation error: " << e.what() << '\n';
    return kExitSimulation;
  } catch (const std::exception& e) {
    std::cerr << "foothold: unexpected error: " << e.what() << '\n';
    return kExitFailure;
  }
  return kExitOk;
}
