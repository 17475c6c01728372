#include "foothold/core/fnv1a.hpp"

#include <gtest/gtest.h>

#include <string>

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

TEST(Fnv1a, DigestNamesTheHashInSixteenHexDigits) {
  Fnv1a64 h;
  EXPECT_EQ(h.digest(), "fnv1a64:cbf29ce484222325");
  h.add("foobar");
  EXPECT_EQ(h.digest(), "fnv1a64:85944171f73967e8");
  // Leading zeros are kept: 16 digits whatever the value (about one text in
  // 16 has a hash below 2^60).
  int small = 0;
  for (int k = 0; k < 200; ++k) {
    Fnv1a64 g;
    g.add("key" + std::to_string(k));
    const std::string d = g.digest();
    ASSERT_EQ(d.size(), 24u);
    EXPECT_EQ(std::stoull(d.substr(8), nullptr, 16), g.value()) << k;
    if (g.value() < (1ULL << 60U)) {
      ++small;
      EXPECT_EQ(d[8], '0') << d;
    }
  }
  EXPECT_GT(small, 0);
}

}  // namespace
}  // namespace foothold
