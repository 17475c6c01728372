// The subcommands of the `foothold` tool. Each is defined in
// commands/<name>_command.cpp and adds itself to the top-level app; the
// commands stay thin: parse options, call the libraries, write results.
#pragma once

#include <CLI/CLI.hpp>

namespace foothold::cli {

void addTerrainCommand(CLI::App& app);
void addScanCommand(CLI::App& app);
void addFeaturesCommand(CLI::App& app);
void addLearnCommand(CLI::App& app);
void addPredictCommand(CLI::App& app);
void addScoreCommand(CLI::App& app);
void addWalkCommand(CLI::App& app);
void addCollectCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addEvaluateCommand(CLI::App& app);
void addScenarioCommand(CLI::App& app);
void addReproduceCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addGauntletCommand(CLI::App& app);
void addTrainCommand(CLI::App& app);

}  // namespace foothold::cli
