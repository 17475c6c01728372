#include "foothold/harness/parallel_trials.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold {

int resolveJobs(int jobs) {
  if (jobs < 0)
    throw InputError("jobs: " + std::to_string(jobs) + " is negative (0 = one per core)");
  if (jobs > 0) return jobs;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::size_t forEachTrial(std::span<const std::size_t> trials, const ParallelOptions& options,
                         const std::function<void(std::size_t trial)>& work) {
  const int jobs = resolveJobs(options.jobs);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> completed{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mutex;

  auto worker = [&]() {
    while (true) {
      if (failed.load() || (options.stop_requested && options.stop_requested())) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= trials.size()) return;
      try {
        work(trials[k]);
        completed.fetch_add(1);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
        failed.store(true);
        return;
      }
    }
  };

  const auto threads = static_cast<std::size_t>(jobs);
  if (threads <= 1 || trials.size() <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(std::min(threads, trials.size()));
    for (std::size_t t = 0; t < std::min(threads, trials.size()); ++t)
      pool.emplace_back(worker);
    for (std::thread& thread : pool)
      thread.join();
  }
  if (first_error) std::rethrow_exception(first_error);
  return completed.load();
}

}  // namespace foothold
