// Comma-separated numbers: the "x,y" and "x,y,z" values of options and
// configs (a start position, a foot direction, a terrain size).
//
// Each field must be one finite number, blanks around it allowed; a wrong
// count, an empty field, trailing text, NaN, an infinity or a number beyond
// the double range is an InputError naming the option and the text.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string_view>
#include <vector>

namespace foothold {

/// Exactly `expected` comma-separated finite numbers; InputError naming `what` otherwise.
[[nodiscard]] std::vector<double> parseNumberList(std::string_view text, std::size_t expected,
                                                  std::string_view what);
/// "x,y".
[[nodiscard]] Eigen::Vector2d parseVector2(std::string_view text, std::string_view what);
/// "x,y,z".
[[nodiscard]] Eigen::Vector3d parseVector3(std::string_view text, std::string_view what);

}  // namespace foothold
