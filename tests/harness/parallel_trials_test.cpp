// forEachTrial: every index once, on any number of threads; errors and stops.
#include "foothold/harness/parallel_trials.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

std::vector<std::size_t> indices(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), 100);
  return v;
}

TEST(ParallelTrials, CallsEveryTrialExactlyOnceWhateverTheJobs) {
  for (int jobs : {1, 2, 5}) {
    std::vector<std::atomic<int>> calls(300);
    const std::vector<std::size_t> trials = indices(150);
    ParallelOptions options;
    options.jobs = jobs;
    const std::size_t done =
        forEachTrial(trials, options, [&](std::size_t t) { calls[t].fetch_add(1); });
    EXPECT_EQ(done, trials.size());
    for (std::size_t t = 0; t < calls.size(); ++t) {
      EXPECT_EQ(calls[t].load(), (t >= 100 && t < 250) ? 1 : 0)
          << "trial " << t << ", jobs " << jobs;
    }
  }
}

TEST(ParallelTrials, UsesSeveralThreadsWhenAsked) {
  std::mutex mutex;
  std::vector<std::thread::id> ids;
  ParallelOptions options;
  options.jobs = 3;
  const std::vector<std::size_t> trials = indices(30);
  forEachTrial(trials, options, [&](std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const std::lock_guard lock(mutex);
    if (std::find(ids.begin(), ids.end(), std::this_thread::get_id()) == ids.end()) {
      ids.push_back(std::this_thread::get_id());
    }
  });
  EXPECT_GE(ids.size(), 2u);
}

TEST(ParallelTrials, RethrowsTheFirstErrorAndStartsNoMoreTrials) {
  const std::vector<std::size_t> trials = indices(1000);
  const auto failAt103 = [](std::atomic<int>& calls) {
    return [&calls](std::size_t t) {
      calls.fetch_add(1);
      if (t == 103) throw std::runtime_error("trial 103 failed");
    };
  };
  // On one thread, in order: the fourth trial throws and no fifth starts.
  std::atomic<int> calls{0};
  ParallelOptions options;
  options.jobs = 1;
  EXPECT_THROW(forEachTrial(trials, options, failAt103(calls)), std::runtime_error);
  EXPECT_EQ(calls.load(), 4);
  // On several threads the error still reaches the caller.
  std::atomic<int> parallel_calls{0};
  options.jobs = 3;
  EXPECT_THROW(forEachTrial(trials, options, failAt103(parallel_calls)), std::runtime_error);
}

TEST(ParallelTrials, StopsStartingTrialsWhenAskedTo) {
  std::atomic<int> calls{0};
  ParallelOptions options;
  options.jobs = 1;
  options.stop_requested = [&]() { return calls.load() >= 7; };
  const std::vector<std::size_t> trials = indices(100);
  EXPECT_EQ(forEachTrial(trials, options, [&](std::size_t) { calls.fetch_add(1); }), 7u);
}

TEST(ParallelTrials, ResolvesJobs) {
  EXPECT_EQ(resolveJobs(3), 3);
  EXPECT_GE(resolveJobs(0), 1);
  EXPECT_THROW((void)resolveJobs(-1), InputError);
}

}  // namespace
}  // namespace foothold
