#include "cli_support.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/grid/map_io.hpp"

namespace foothold::cli {
namespace {

std::atomic<bool> g_interrupt_flag{false};

extern "C" void raiseInterruptFlag(int /*signal*/) {
  g_interrupt_flag.store(true);
}

}  // namespace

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

std::vector<std::string> splitList(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  std::string item;
  for (char c : text + ",") {
    if (c == ',') {
      const auto first = item.find_first_not_of(' ');
      const auto last = item.find_last_not_of(' ');
      if (first == std::string::npos) {
        throw InputError(option + ": empty item in '" + text + "'");
      }
      items.push_back(item.substr(first, last - first + 1));
      item.clear();
    } else {
      item += c;
    }
  }
  return items;
}

}  // namespace foothold::cli
