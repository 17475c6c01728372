// Process- and thread-level set-up of the Open Dynamics Engine.
//
// ODE needs dInitODE2 once per process and dAllocateODEDataForThread in each
// thread that uses it; every simulation object calls prepareOdeForThisThread()
// in its constructor, so callers never have to. Several simulations may run
// in parallel threads, one world each.
//
// Determinism: ODE's QuickStep solver reorders constraint rows with ODE's own
// random generator (dRand), which the library keeps in one process-wide
// variable. Simulations running in parallel threads would draw from that one
// stream in an unpredictable interleaving, and no seed could make a run
// repeatable. foothold therefore provides its own definitions of dRand,
// dRandGetSeed and dRandSetSeed (the same linear congruential generator,
// with thread-local state); because libode calls dRand through its
// procedure linkage table, the dynamic linker binds those calls to
// foothold's definitions. Each simulation additionally saves and restores
// the generator state around its own steps, so interleaved simulations in
// one thread are independent too. odeRandomIsThreadLocal() checks at run
// time that the binding took effect.
//
// ODE's error and debug handlers are replaced by ones that throw
// SimulationError (ODE's default would abort the process); its warnings are
// counted, not printed.
#pragma once

#include <cstdint>

namespace foothold {

/// Initialises ODE for the process (once) and for the calling thread (once
/// per thread). Thread-safe; cheap after the first call in a thread. Throws
/// SimulationError when the installed ODE is not double precision.
void prepareOdeForThisThread();

/// True when libode's internal random draws use foothold's thread-local
/// generator (see above), so that seeded runs in parallel threads are
/// repeatable. False would mean parallel seeded runs are not bit-identical.
[[nodiscard]] bool odeRandomIsThreadLocal();

/// Number of warnings ODE has issued in this process (dMessage).
[[nodiscard]] std::uint64_t odeWarningCount() noexcept;

}  // namespace foothold
