// Internal to the sim module: per-world ODE threading and random state.
#pragma once

#include <ode/ode.h>

#include <cstdint>

namespace foothold::sim_detail {

static_assert(sizeof(dReal) == 8, "foothold needs ODE built in double precision (dDOUBLE)");

/// A world's own (self-threaded) threading implementation. Without one,
/// every world steps through ODE's single process-wide default
/// implementation, whose job list is not safe to use from several threads
/// at once (it fails an internal assertion when worlds step in parallel).
class WorldThreading {
 public:
  explicit WorldThreading(dWorldID world)
      : world_(world), impl_(dThreadingAllocateSelfThreadedImplementation()) {
    dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(impl_),
                                         impl_);
  }
  ~WorldThreading() {
    dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
    dThreadingFreeImplementation(impl_);
  }
  WorldThreading(const WorldThreading&) = delete;
  WorldThreading& operator=(const WorldThreading&) = delete;

 private:
  dWorldID world_;
  dThreadingImplementationID impl_;
};

/// Installs a world's ODE random state for the duration of one step and
/// saves the advanced state back when it goes out of scope.
class OdeRandomScope {
 public:
  explicit OdeRandomScope(std::uint32_t& state) : state_(state) {
    dRandSetSeed(static_cast<unsigned long>(state_));
  }
  ~OdeRandomScope() { state_ = static_cast<std::uint32_t>(dRandGetSeed()); }
  OdeRandomScope(const OdeRandomScope&) = delete;
  OdeRandomScope& operator=(const OdeRandomScope&) = delete;

 private:
  std::uint32_t& state_;
};

}  // namespace foothold::sim_detail
