// Small functions shared by the subcommands: parsing "x,y" style vectors,
// exit codes, and progress output.
#pragma once

#include <Eigen/Core>
#include <string>

namespace foothold::cli {

/// Exit codes of the tool: 0 success, 1 unexpected failure, 2 bad input
/// (arguments, files, parameters), 3 simulation diverged.
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2, kExitSimulation = 3 };

/// Parses "x,y" (metres or whatever the option documents); throws InputError
/// naming `option` on anything but two finite numbers.
Eigen::Vector2d parseVector2(const std::string& text, const std::string& option);
/// Parses "x,y,z"; throws InputError naming `option` otherwise.
Eigen::Vector3d parseVector3(const std::string& text, const std::string& option);

}  // namespace foothold::cli
