// Whole numbers read from the result files and journals that foothold reads
// back (sample sidecars, walk journals). nlohmann's get<int>() converts any
// JSON number without a check: a fraction is truncated, and a number outside
// the type's range (1e43) is undefined behaviour. These accept only a JSON
// integer that the type can hold, and say which field is wrong otherwise.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold {

/// A field that is not the whole number it must be: bad input, which a
/// reader prefixes with its file.
class JsonFieldError : public InputError {
 public:
  using InputError::InputError;
};

/// `value` as an Int; JsonFieldError naming `what` unless it is a JSON
/// integer in Int's range.
template <typename Int>
[[nodiscard]] Int jsonInteger(const nlohmann::json& value, const std::string& what) {
  if (value.is_number_unsigned()) {
    const auto u = value.get<std::uint64_t>();
    if (std::in_range<Int>(u)) return static_cast<Int>(u);
  } else if (value.is_number_integer()) {
    const auto s = value.get<std::int64_t>();
    if (std::in_range<Int>(s)) return static_cast<Int>(s);
  }
  throw JsonFieldError(what + " must be a whole number in [" +
                       std::to_string(std::numeric_limits<Int>::min()) + ", " +
                       std::to_string(std::numeric_limits<Int>::max()) + "], got " + value.dump());
}

/// The integer at `key` of the object `object` (nlohmann::json::out_of_range
/// when the key is missing, as at()).
template <typename Int>
[[nodiscard]] Int jsonIntegerAt(const nlohmann::json& object, const char* key) {
  return jsonInteger<Int>(object.at(key), std::string("'") + key + "'");
}

/// The list of integers at `key`; JsonFieldError unless it is a list of them.
template <typename Int>
[[nodiscard]] std::vector<Int> jsonIntegersAt(const nlohmann::json& object, const char* key) {
  const nlohmann::json& list = object.at(key);
  if (!list.is_array()) throw JsonFieldError(std::string("'") + key + "' must be a list");
  std::vector<Int> out;
  out.reserve(list.size());
  for (const nlohmann::json& item : list)
    out.push_back(jsonInteger<Int>(item, std::string("an item of '") + key + "'"));
  return out;
}

}  // namespace foothold
