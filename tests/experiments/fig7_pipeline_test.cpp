// The pipeline's collection step: a complete file of the same protocol is
// reused, anything else is collected afresh.
#include "foothold/experiments/fig7_pipeline.hpp"

#include <gtest/gtest.h>

#include "foothold/harness/sample_files.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;
using testing_support::readFile;
using testing_support::ScratchDirectory;
using testing_support::smallRandomProtocol;

class Fig7Pipeline : public ScratchDirectory {};

TEST_F(Fig7Pipeline, ReusesACompleteCollectionOfTheSameProtocolOnly) {
  CollectionProtocol protocol = smallRandomProtocol(1);
  protocol.random.distance = 0.08;
  const fs::path path = dir_ / "samples-random.csv";
  EXPECT_GT(collectOrReuse(protocol, path, 1, nullptr, nullptr), 0.0);
  const std::string first = readFile(path);
  EXPECT_EQ(collectOrReuse(protocol, path, 1, nullptr, nullptr), 0.0);  // reused
  EXPECT_EQ(readFile(path), first);

  protocol.seed += 1;  // another experiment: collected again, replacing the file
  EXPECT_GT(collectOrReuse(protocol, path, 1, nullptr, nullptr), 0.0);
  EXPECT_NE(readFile(path), first);
  EXPECT_EQ(readSampleSidecar(path).protocol, protocolDescription(protocol));
}

}  // namespace
}  // namespace foothold
