#include "foothold/core/fnv1a.hpp"

#include <gtest/gtest.h>

namespace foothold {
namespace {

// The published FNV-1a 64-bit test vectors (Fowler, Noll, Vo).
TEST(Fnv1a, MatchesThePublishedVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1a, PiecesHashAsTheirConcatenation) {
  Fnv1a64 h;
  h.add("foo");
  h.add("");
  h.add("bar");
  EXPECT_EQ(h.value(), fnv1a64("foobar"));
  static_assert(fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
}

}  // namespace
}  // namespace foothold
