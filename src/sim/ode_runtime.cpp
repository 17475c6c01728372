#include "foothold/sim/ode_runtime.hpp"

#include <ode/ode.h>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <string>

#include "foothold/core/error.hpp"
#include "ode_runtime_internal.hpp"

// ODE's random generator with thread-local state (see ode_runtime.hpp). The
// recurrence is ODE's own, so a single-threaded run draws exactly the
// numbers libode would.
namespace {
thread_local std::uint32_t t_ode_random_state = 0;
}  // namespace

extern "C" {
unsigned long dRand(void) {
  t_ode_random_state = 1664525u * t_ode_random_state + 1013904223u;
  return t_ode_random_state;
}
unsigned long dRandGetSeed(void) {
  return t_ode_random_state;
}
void dRandSetSeed(unsigned long seed) {
  t_ode_random_state = static_cast<std::uint32_t>(seed);
}
}

namespace foothold {
namespace {

std::atomic<std::uint64_t> g_warnings{0};
bool g_random_thread_local = false;

std::string format(const char* fmt, va_list ap) {
  char buffer[512];
  std::vsnprintf(buffer, sizeof buffer, fmt, ap);
  return buffer;
}

[[noreturn]] void throwOdeError(int errnum, const char* msg, va_list ap) {
  throw SimulationError("ODE error " + std::to_string(errnum) + ": " + format(msg, ap));
}

void countOdeWarning(int, const char*, va_list) {
  g_warnings.fetch_add(1);
}

// libode's dRandInt calls dRand through its PLT: if our dRand is bound, the
// thread-local state advances by exactly one step of the recurrence.
bool checkRandomBinding() {
  const std::uint32_t saved = t_ode_random_state;
  t_ode_random_state = 12345u;
  (void)dRandInt(1000);
  const bool bound = t_ode_random_state == 1664525u * 12345u + 1013904223u;
  t_ode_random_state = saved;
  return bound;
}

struct ProcessRuntime {
  ProcessRuntime() {
    if (dInitODE2(0) == 0) throw SimulationError("ODE initialisation (dInitODE2) failed");
    if (dCheckConfiguration("ODE_double_precision") == 0) {
      throw SimulationError("the installed ODE is not built in double precision");
    }
    dSetErrorHandler(&throwOdeError);
    dSetDebugHandler(&throwOdeError);
    dSetMessageHandler(&countOdeWarning);
    g_random_thread_local = checkRandomBinding();
  }
  ~ProcessRuntime() { dCloseODE(); }
};

struct ThreadRuntime {
  ThreadRuntime() {
    if (dAllocateODEDataForThread(dAllocateMaskAll) == 0) {
      throw SimulationError("ODE could not allocate its per-thread data");
    }
  }
  ~ThreadRuntime() { dCleanupODEAllDataForThread(); }
};

ProcessRuntime& processRuntime() {
  static ProcessRuntime runtime;  // thread-safe initialisation (C++11 statics)
  return runtime;
}

}  // namespace

void prepareOdeForThisThread() {
  (void)processRuntime();
  thread_local ThreadRuntime thread_runtime;
  (void)thread_runtime;
}

bool odeRandomIsThreadLocal() {
  (void)processRuntime();
  return g_random_thread_local;
}

std::uint64_t odeWarningCount() noexcept {
  return g_warnings.load();
}

}  // namespace foothold
