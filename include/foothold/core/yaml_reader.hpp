// Strict reading of YAML configuration documents.
//
// foothold's configuration files (robot, gait, simulation engine, sensor,
// elevation map, a map's sidecar) are written by hand, so a typo must be an
// error, never a silent default. YamlSection reads one mapping of such a
// document strictly: every key must be one the loader asks for, every value
// must have the right type, and every error is a foothold::InputError
// (core/error.hpp) whose message starts with the source and names the dotted
// key path, e.g. `ragno.yaml: leg.femur.length: must be a number, got 'long'`.
//
// A loader asks for each key it knows (read: optional, the value keeps its
// default when the key is absent; require: the key must be there), then
// calls finish() on the document, which reports the first key that nothing
// asked for, in the document and in every section read from it.
//
// yaml-cpp stays in the implementation and core links it privately: the
// header names only standard and Eigen types, so the modules that read
// configurations neither compile against yaml-cpp nor depend on its version.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold {

struct YamlSectionState;  // yaml_reader.cpp: the yaml-cpp node and the keys asked for

/// One mapping of a YAML document. A copy is a second handle on the same
/// section: what one copy reads counts as known for the other.
class YamlSection {
 public:
  /// The document in `text`; `source` starts every message ("gait.yaml",
  /// "sensor config 'x.yaml'"). An empty document is an empty mapping. Text
  /// that is not YAML, a document that is not a mapping, a key that is not a
  /// plain name and a key given twice are InputErrors.
  [[nodiscard]] static YamlSection parse(std::string_view text, std::string source);

  /// Whether `key` is present, with any value; it counts as known.
  [[nodiscard]] bool has(std::string_view key);

  // Optional keys: when `key` is absent, `value` keeps what it holds. A key
  // that is present must hold the type asked for: null is not a value.

  /// A finite number (NaN and infinities are refused).
  void read(std::string_view key, double& value);
  /// An integer: a YAML integer, or a whole number such as 20.0 or 1e2.
  void read(std::string_view key, int& value);
  /// true or false (YAML's yes/no, on/off as well).
  void read(std::string_view key, bool& value);
  /// Any scalar, as written.
  void read(std::string_view key, std::string& value);
  /// A list of any length of finite numbers.
  void read(std::string_view key, std::vector<double>& value);
  /// A list of any length of integers.
  void read(std::string_view key, std::vector<int>& value);
  /// A list of any length of scalars.
  void read(std::string_view key, std::vector<std::string>& value);
  /// A list of exactly N finite numbers.
  template <int N>
  void read(std::string_view key, Eigen::Matrix<double, N, 1>& value) {
    Eigen::Matrix<double, N, 1> numbers = Eigen::Matrix<double, N, 1>::Zero();
    if (readNumbers(key, std::span<double>(numbers.data(), N))) value = numbers;
  }
  /// Any of the above, set only when the key is present.
  template <typename T>
  void read(std::string_view key, std::optional<T>& value) {
    if (!has(key)) return;
    T item = initialValue<T>();
    read(key, item);
    value = std::move(item);
  }

  /// A number that may also be infinite (.inf, -.inf), for the keys whose
  /// validation gives infinity a meaning such as "no limit"; NaN is refused.
  void readNumberOrInfinity(std::string_view key, double& value);

  /// A finite angle written in degrees, stored in radians.
  void readDegrees(std::string_view key, double& radians);

  /// A scalar turned into a value by `parse(std::string_view)`, whose
  /// InputError is reported under the key.
  template <typename Value, typename Parse>
  void readEnum(std::string_view key, Value& value, Parse parse) {
    if (!has(key)) return;
    std::string text;
    read(key, text);
    try {
      value = parse(std::string_view(text));
    } catch (const InputError& error) {
      fail(key, error.what());
    }
  }

  /// A required key: absent or null is "missing required key".
  template <typename T>
  [[nodiscard]] T require(std::string_view key) {
    requirePresent(key);
    T value = initialValue<T>();
    read(key, value);
    return value;
  }

  /// A required angle in degrees, returned in radians.
  [[nodiscard]] double requireDegrees(std::string_view key);

  /// The mapping under `key`; absent or null, it is an empty section, so
  /// that every key read from it keeps its default.
  [[nodiscard]] YamlSection child(std::string_view key);
  /// The mapping under `key`, which must be present.
  [[nodiscard]] YamlSection requireChild(std::string_view key);

  /// Reports the first key of this section, then of each section read from
  /// it, that nothing asked for.
  void finish() const;

  /// Throws "SOURCE: PATH.KEY: WHAT".
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  /// Throws "SOURCE: PATH: WHAT", or "SOURCE: WHAT" for the document.
  [[noreturn]] void fail(const std::string& what) const;

  /// Runs `check` (typically a validate()) and puts this section's source
  /// and path before the message of any InputError it throws.
  template <typename Check>
  decltype(auto) withSource(Check&& check) const {
    try {
      return std::forward<Check>(check)();
    } catch (const InputError& error) {
      fail(error.what());
    }
  }

 private:
  explicit YamlSection(std::shared_ptr<YamlSectionState> state);

  // Fills all of `numbers` and returns true, or returns false when `key` is
  // absent; any other length is an error.
  bool readNumbers(std::string_view key, std::span<double> numbers);
  void requirePresent(std::string_view key);

  template <typename T>
  static T initialValue() {
    if constexpr (requires { T::Zero(); }) {
      return T::Zero();  // Eigen leaves a default-constructed vector uninitialised
    } else {
      return T{};
    }
  }

  std::shared_ptr<YamlSectionState> state_;
};

}  // namespace foothold
