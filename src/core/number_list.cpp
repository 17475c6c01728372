#include "foothold/core/number_list.hpp"

#include <cctype>
#include <cmath>
#include <exception>
#include <sstream>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {

std::vector<double> parseNumberList(std::string_view text, std::size_t expected,
                                    std::string_view what) {
  const std::string whole(text);
  const std::string option(what);
  std::vector<double> values;
  std::stringstream stream(whole);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used])))
      ++used;
    if (used == 0 || used != item.size() || !std::isfinite(value)) {
      throw InputError(option + ": '" + item + "' is not a finite number (in '" + whole + "')");
    }
    values.push_back(value);
    if (values.size() > expected) break;  // a long list of fields is wrong already
  }
  if (values.size() != expected) {
    throw InputError(option + ": expected " + std::to_string(expected) +
                     " comma-separated numbers, got '" + whole + "'");
  }
  return values;
}

Eigen::Vector2d parseVector2(std::string_view text, std::string_view what) {
  const std::vector<double> v = parseNumberList(text, 2, what);
  return {v[0], v[1]};
}

Eigen::Vector3d parseVector3(std::string_view text, std::string_view what) {
  const std::vector<double> v = parseNumberList(text, 3, what);
  return {v[0], v[1], v[2]};
}

}  // namespace foothold
