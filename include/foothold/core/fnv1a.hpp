// FNV-1a (64 bit): the one hash foothold uses for identities that must stay
// the same across runs, builds and machines — a journal's plan, a training
// data digest, a per-family seed constant. It is not a cryptographic hash:
// it tells apart what differs by accident, not by design.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace foothold {

/// FNV-1a, fed piece by piece (the hash of the concatenation).
class Fnv1a64 {
 public:
  constexpr void add(std::string_view bytes) noexcept {
    for (const char c : bytes) {
      hash_ ^= static_cast<unsigned char>(c);
      hash_ *= 0x100000001b3ULL;
    }
  }
  [[nodiscard]] constexpr std::uint64_t value() const noexcept { return hash_; }
  /// "fnv1a64:" and the hash in 16 lower-case hex digits: how foothold's
  /// files name a digest (a model's training data, a collection's gait).
  [[nodiscard]] std::string digest() const {
    std::string text = "fnv1a64:0000000000000000";
    std::uint64_t v = hash_;
    for (std::size_t i = text.size(); v != 0; v >>= 4U)
      text[--i] = "0123456789abcdef"[v & 0xFU];
    return text;
  }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

/// FNV-1a of `bytes`.
[[nodiscard]] constexpr std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  Fnv1a64 h;
  h.add(bytes);
  return h.value();
}

}  // namespace foothold
