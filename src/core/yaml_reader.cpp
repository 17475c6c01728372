#include "foothold/core/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "foothold/core/angles.hpp"

namespace foothold {

struct YamlSectionState {
  std::shared_ptr<const std::string> source;
  std::string path;  // dotted; empty for the document
  // Keys are checked once (plain and unique) and looked up here, not through
  // yaml-cpp's node[], which converts every key again on each lookup.
  std::vector<std::pair<std::string, YAML::Node>> entries;  // in document order
  std::vector<std::string> known;                           // in the order asked for
  std::vector<std::pair<std::string, std::shared_ptr<YamlSectionState>>> children;

  [[nodiscard]] std::string keyPath(std::string_view key) const {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(*source + ": " + (where.empty() ? std::string() : where + ": ") + what);
  }

  // The value under `key`, or nullptr; either way the key is now known.
  const YAML::Node* lookUp(std::string_view key) {
    if (std::find(known.begin(), known.end(), key) == known.end()) known.emplace_back(key);
    for (const auto& [name, value] : entries) {
      if (name == key) return &value;
    }
    return nullptr;
  }
};

namespace {

// What a value that has the wrong type is, for the message.
std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "no value";
}

enum class Infinity { kRefused, kAllowed };

double toNumber(const YAML::Node& node, const YamlSectionState& state, const std::string& path,
                Infinity infinity = Infinity::kRefused) {
  double number = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, number)) {
    state.fail(path, "must be a number, got " + describe(node));
  }
  if (infinity == Infinity::kRefused && !std::isfinite(number)) {
    state.fail(path, "must be a finite number, got " + describe(node));
  }
  if (std::isnan(number)) state.fail(path, "must be a number, got " + describe(node));
  return number;
}

int toInteger(const YAML::Node& node, const YamlSectionState& state, const std::string& path) {
  int integer = 0;
  if (node.IsScalar() && YAML::convert<int>::decode(node, integer)) return integer;
  // Whole decimals (20.0, 1e2) count too: files written by a script that
  // prints every number as a float must keep loading.
  double number = 0.0;
  if (node.IsScalar() && YAML::convert<double>::decode(node, number) &&
      number == std::floor(number) && number >= std::numeric_limits<int>::min() &&
      number <= std::numeric_limits<int>::max()) {
    return static_cast<int>(number);
  }
  state.fail(path, "must be an integer, got " + describe(node));
}

bool toBool(const YAML::Node& node, const YamlSectionState& state, const std::string& path) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    state.fail(path, "must be true or false, got " + describe(node));
  }
  return value;
}

std::string toText(const YAML::Node& node, const YamlSectionState& state, const std::string& path) {
  if (!node.IsScalar()) state.fail(path, "must be a string, got " + describe(node));
  return node.Scalar();
}

double toFiniteNumber(const YAML::Node& node, const YamlSectionState& state,
                      const std::string& path) {
  return toNumber(node, state, path);
}

template <typename T, typename Convert>
void readList(YamlSectionState& state, std::string_view key, std::vector<T>& value,
              Convert convert) {
  const YAML::Node* node = state.lookUp(key);
  if (!node) return;
  const std::string path = state.keyPath(key);
  if (!node->IsSequence()) state.fail(path, "must be a list, got " + describe(*node));
  std::vector<T> items;
  items.reserve(node->size());
  for (std::size_t i = 0; i < node->size(); ++i) {
    items.push_back(convert((*node)[i], state, path + "[" + std::to_string(i) + "]"));
  }
  value = std::move(items);
}

std::shared_ptr<YamlSectionState> makeState(const YAML::Node& node, std::string path,
                                            std::shared_ptr<const std::string> source) {
  auto state = std::make_shared<YamlSectionState>();
  state->source = std::move(source);
  state->path = std::move(path);
  if (!node.IsDefined() || node.IsNull()) return state;
  if (!node.IsMap()) {
    if (state->path.empty())
      state->fail("", "the document must be a mapping, got " + describe(node));
    state->fail(state->path, "must be a mapping, got " + describe(node));
  }
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) state->fail(state->path, "every key must be a plain name");
    std::string key = entry.first.Scalar();
    for (const auto& [name, value] : state->entries) {
      if (name == key) state->fail(state->keyPath(key), "duplicate key");
    }
    state->entries.emplace_back(std::move(key), entry.second);
  }
  return state;
}

}  // namespace

YamlSection::YamlSection(std::shared_ptr<YamlSectionState> state) : state_(std::move(state)) {}

YamlSection YamlSection::parse(std::string_view text, std::string source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& error) {
    throw InputError(source + ": not valid YAML: " + error.what());
  }
  return YamlSection(makeState(root, "", std::make_shared<const std::string>(std::move(source))));
}

bool YamlSection::has(std::string_view key) {
  return state_->lookUp(key) != nullptr;
}

void YamlSection::read(std::string_view key, double& value) {
  if (const YAML::Node* node = state_->lookUp(key)) {
    value = toNumber(*node, *state_, state_->keyPath(key));
  }
}

void YamlSection::read(std::string_view key, int& value) {
  if (const YAML::Node* node = state_->lookUp(key)) {
    value = toInteger(*node, *state_, state_->keyPath(key));
  }
}

void YamlSection::read(std::string_view key, bool& value) {
  if (const YAML::Node* node = state_->lookUp(key)) {
    value = toBool(*node, *state_, state_->keyPath(key));
  }
}

void YamlSection::read(std::string_view key, std::string& value) {
  if (const YAML::Node* node = state_->lookUp(key)) {
    value = toText(*node, *state_, state_->keyPath(key));
  }
}

void YamlSection::read(std::string_view key, std::vector<double>& value) {
  readList(*state_, key, value, toFiniteNumber);
}

void YamlSection::read(std::string_view key, std::vector<int>& value) {
  readList(*state_, key, value, toInteger);
}

void YamlSection::read(std::string_view key, std::vector<std::string>& value) {
  readList(*state_, key, value, toText);
}

void YamlSection::readNumberOrInfinity(std::string_view key, double& value) {
  if (const YAML::Node* node = state_->lookUp(key)) {
    value = toNumber(*node, *state_, state_->keyPath(key), Infinity::kAllowed);
  }
}

void YamlSection::readDegrees(std::string_view key, double& radians) {
  if (const YAML::Node* node = state_->lookUp(key)) {
    radians = toNumber(*node, *state_, state_->keyPath(key)) * kRadiansPerDegree;
  }
}

double YamlSection::requireDegrees(std::string_view key) {
  double radians = 0.0;
  requirePresent(key);
  readDegrees(key, radians);
  return radians;
}

bool YamlSection::readNumbers(std::string_view key, std::span<double> numbers) {
  const YAML::Node* node = state_->lookUp(key);
  if (!node) return false;
  const std::string path = state_->keyPath(key);
  if (!node->IsSequence() || node->size() != numbers.size()) {
    const std::string got =
        node->IsSequence() ? "a list of " + std::to_string(node->size()) : describe(*node);
    state_->fail(path,
                 "must be a list of " + std::to_string(numbers.size()) + " numbers, got " + got);
  }
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    numbers[i] = toNumber((*node)[i], *state_, path + "[" + std::to_string(i) + "]");
  }
  return true;
}

void YamlSection::requirePresent(std::string_view key) {
  const YAML::Node* node = state_->lookUp(key);
  if (!node || node->IsNull()) fail(key, "missing required key");
}

YamlSection YamlSection::child(std::string_view key) {
  const YAML::Node* node = state_->lookUp(key);
  // One state per key, so that two reads of the same section share what is known.
  for (const auto& [name, section] : state_->children) {
    if (name == key) return YamlSection(section);
  }
  std::shared_ptr<YamlSectionState> section =
      makeState(node ? *node : YAML::Node(), state_->keyPath(key), state_->source);
  state_->children.emplace_back(std::string(key), section);
  return YamlSection(section);
}

YamlSection YamlSection::requireChild(std::string_view key) {
  requirePresent(key);
  return child(key);
}

void YamlSection::finish() const {
  for (const auto& [name, value] : state_->entries) {
    if (std::find(state_->known.begin(), state_->known.end(), name) != state_->known.end()) {
      continue;
    }
    std::string known;
    for (const std::string& candidate : state_->known) {
      known += (known.empty() ? " (known: " : ", ") + candidate;
    }
    fail(name, "unknown key" + known + (known.empty() ? "" : ")"));
  }
  for (const auto& [name, section] : state_->children)
    YamlSection(section).finish();
}

void YamlSection::fail(std::string_view key, const std::string& what) const {
  state_->fail(state_->keyPath(key), what);
}

void YamlSection::fail(const std::string& what) const {
  state_->fail(state_->path, what);
}

}  // namespace foothold
