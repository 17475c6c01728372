// Finding an item given twice in a list.
//
// Options that name a set — terrain families, planners, data sources,
// primitive heights and yaws — refuse a repeat: it would walk, sweep or pool
// the same thing twice and weigh it double. firstRepeat finds the repeat; the
// caller words the message.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace foothold {

/// Where a list first repeats itself: items[again] equals the earlier
/// items[first]. again == the list's size when all items differ.
struct RepeatedItem {
  std::size_t first = 0;
  std::size_t again = 0;
};

/// The first item equal (by `same`) to an earlier one.
template <typename T, typename Same = std::equal_to<T>>
[[nodiscard]] RepeatedItem firstRepeat(const std::vector<T>& items, Same same = {}) {
  for (std::size_t again = 1; again < items.size(); ++again) {
    for (std::size_t first = 0; first < again; ++first) {
      if (same(items[first], items[again])) return {first, again};
    }
  }
  return {0, items.size()};
}

}  // namespace foothold
