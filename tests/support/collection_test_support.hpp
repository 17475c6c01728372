// Support for the harness and experiments tests: a scratch directory per test, whole-file
// reads, running the built `foothold` tool, and small protocols that keep the
// simulated walks short.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "foothold/core/error.hpp"
#include "foothold/harness/collection_protocol.hpp"
#include "support/cli_runner.hpp"
#include "support/scratch_directory.hpp"

namespace foothold::testing_support {

namespace fs = std::filesystem;

/// A fresh directory named after the running test, removed afterwards (`dir_`).
using ScratchDirectory = test_support::ScratchTest;

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using test_support::CliResult;
using test_support::runCli;

/// Expects the default protocol of `strategy`, after `change(protocol)`, to
/// fail validation with an InputError whose message contains `words`.
template <typename Change>
void expectProtocolError(CollectionStrategy strategy, Change change, const std::string& words) {
  CollectionProtocol p = defaultCollectionProtocol(strategy);
  change(p);
  try {
    p.validate();
    ADD_FAILURE() << "no error for " << words;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

/// A random-strategy protocol of `trials` short walks (0.12 m: three body steps).
inline CollectionProtocol smallRandomProtocol(std::size_t trials, std::uint64_t seed = 7) {
  CollectionProtocol p = defaultCollectionProtocol(CollectionStrategy::kRandom);
  p.trials = trials;
  p.seed = seed;
  p.random.distance = 0.12;
  return p;
}

/// A primitive sweep of one kind at one height and yaw (two trials: the tripods).
inline CollectionProtocol smallPrimitiveProtocol(PrimitiveKind kind, double height, double yaw_deg,
                                                 std::uint64_t seed = 7) {
  CollectionProtocol p = defaultCollectionProtocol(CollectionStrategy::kPrimitives);
  p.seed = seed;
  p.primitives.kinds = {kind};
  p.primitives.heights = {height};
  p.primitives.yaws_deg = {yaw_deg};
  return p;
}

}  // namespace foothold::testing_support
