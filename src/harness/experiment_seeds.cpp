#include "foothold/harness/experiment_seeds.hpp"

namespace foothold {

std::uint64_t mixSeed(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t deriveSeed(std::uint64_t base, SeedStream stream, std::uint64_t index) noexcept {
  // Chained mixing: (base, stream, index) ↦ seed without the collisions a
  // plain XOR of the three would have.
  return mixSeed(mixSeed(mixSeed(base) ^ static_cast<std::uint64_t>(stream)) ^ index);
}

}  // namespace foothold
