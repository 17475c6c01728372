#include "foothold/learning/coefficient_id.hpp"

#include <algorithm>
#include <cctype>

#include "foothold/core/error.hpp"

namespace foothold {

std::string_view inputName(CoefficientId input) noexcept {
  switch (input) {
    case CoefficientId::kK1:
      return "K1";
    case CoefficientId::kK2:
      return "K2";
    case CoefficientId::kK3:
      return "K3";
    case CoefficientId::kK4:
      return "K4";
  }
  return "K?";
}

CoefficientId parseInput(std::string_view text) {
  std::string_view trimmed = text;
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.front()))) {
    trimmed.remove_prefix(1);
  }
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) {
    trimmed.remove_suffix(1);
  }
  if (trimmed.size() == 2 && (trimmed[0] == 'K' || trimmed[0] == 'k') && trimmed[1] >= '1' &&
      trimmed[1] <= '4') {
    return static_cast<CoefficientId>(trimmed[1] - '1');
  }
  throw InputError("unknown terrain input '" + std::string(text) +
                   "' (expected one of K1, K2, K3, K4)");
}

std::vector<CoefficientId> parseInputList(std::string_view text) {
  if (text.find_first_not_of(" \t") == std::string_view::npos) {
    throw InputError("empty list of terrain inputs (expected e.g. K1,K2,K3)");
  }
  std::vector<CoefficientId> inputs;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const CoefficientId input = parseInput(text.substr(start, comma - start));
    if (std::find(inputs.begin(), inputs.end(), input) != inputs.end()) {
      throw InputError("terrain input " + std::string(inputName(input)) + " appears twice in '" +
                       std::string(text) + "'");
    }
    inputs.push_back(input);
    start = comma + 1;
  }
  return inputs;
}

std::string formatInputList(const std::vector<CoefficientId>& inputs) {
  std::string text;
  for (const CoefficientId input : inputs) {
    if (!text.empty()) text += ',';
    text += inputName(input);
  }
  return text;
}

}  // namespace foothold
