#include "cli_support.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold::cli {
namespace {

std::atomic<bool> g_interrupt_flag{false};

extern "C" void raiseInterruptFlag(int /*signal*/) {
  g_interrupt_flag.store(true);
}

std::vector<double> parseNumbers(const std::string& text, std::size_t expected,
                                 const std::string& option) {
  std::vector<double> values;
  std::stringstream stream(text);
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
      throw InputError(option + ": '" + item + "' is not a finite number (in '" + text + "')");
    }
    values.push_back(value);
  }
  if (values.size() != expected) {
    throw InputError(option + ": expected " + std::to_string(expected) +
                     " comma-separated numbers, got '" + text + "'");
  }
  return values;
}

}  // namespace

Eigen::Vector2d parseVector2(const std::string& text, const std::string& option) {
  const auto v = parseNumbers(text, 2, option);
  return {v[0], v[1]};
}

Eigen::Vector3d parseVector3(const std::string& text, const std::string& option) {
  const auto v = parseNumbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

CLI::Validator atLeast(long long minimum) {
  return CLI::Validator(
      [minimum](std::string& text) -> std::string {
        long long value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (ec != std::errc() || ptr != end || value < minimum) {
          return "must be a whole number >= " + std::to_string(minimum) + ", got '" + text + "'";
        }
        return {};
      },
      ">=" + std::to_string(minimum));
}

void requireFiniteNumbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(begin, &end);
        if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
          return "must be a finite number, got '" + text + "'";
        }
        return {};
      },
      "");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_name().starts_with("FLOAT")) option->check(finite);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    requireFiniteNumbers(*sub);
}

InterruptFlag::InterruptFlag()
    : previous_int_(std::signal(SIGINT, raiseInterruptFlag)),
      previous_term_(std::signal(SIGTERM, raiseInterruptFlag)) {
  g_interrupt_flag.store(false);
}

InterruptFlag::~InterruptFlag() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

const std::atomic<bool>* InterruptFlag::flag() const noexcept {
  return &g_interrupt_flag;
}

}  // namespace foothold::cli
