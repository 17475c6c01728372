// A rigid box on a terrain, pushed by a constant force: the friction test rig.
//
// Slip is what foothold measures and learns from, so the contact friction
// must be Coulomb's law in every direction. This rig uses exactly the
// contact code the hexapod's feet use (isotropic Coulomb friction,
// dContactApprox1, friction direction along the slip) on a box placed flat
// on the terrain surface, applies a constant force at its centre of mass,
// and reports how far it slid, so that tests and docs can compare with the
// closed form: starting from rest, the box slides along the net tangential
// force F_t when |F_t| > μ·N and then travels ½·(|F_t| − μ·N)/m·t².
//
// The body can also be a foot: a sphere that cannot rotate, as a foot at
// the end of a rigid leg. Its one or two contact points are the robot's
// case; the box's four coplanar corners are redundant contacts, on which
// ODE's direct (Dantzig) solver can fail near the friction limit ("LCP
// internal error"), which a foot never showed (docs/simulator.md).
#pragma once

#include <Eigen/Core>

#include "foothold/grid/grid.hpp"
#include "foothold/sim/simulation_params.hpp"

namespace foothold {

/// The body the rig pushes.
enum class SlidingBody {
  kBox,   ///< a box of `size`, laid flat on the surface
  kFoot,  ///< a sphere of radius `foot_radius` whose rotation is locked
};

/// The body, the push and the engine settings.
struct SlidingBlockSetup {
  SlidingBody body = SlidingBody::kBox;
  Eigen::Vector3d size{0.04, 0.04, 0.02};  ///< box edges along its x, y, z [m], > 0
  double foot_radius = 0.008;              ///< kFoot: sphere radius [m], > 0 (Ragno's foot)
  double mass = 0.5;                       ///< [kg], > 0
  double friction = 0.5;                   ///< Coulomb coefficient μ [-], > 0
  /// Where the box's centre is put (x, y) [m]; its underside is laid on the
  /// surface, aligned with the local surface normal.
  Eigen::Vector2d start_xy = Eigen::Vector2d::Zero();
  double yaw = 0.0;  ///< rotation of the box about the surface normal [rad]
  /// Constant force applied at the centre of mass, world frame [N]; gravity
  /// (9.81 m/s² along −z) comes on top.
  Eigen::Vector3d push = Eigen::Vector3d::Zero();
  double duration = 0.5;  ///< simulated time [s], > 0
  /// Contact points per step, 1..8: a box on a plane needs its four corners
  /// (with fewer it rocks and slides wrongly).
  int max_contacts = 8;
  /// time_step, direct_solver, solver_iterations, solver_relaxation,
  /// erp / cfm and contact_erp / contact_cfm are used.
  SimulationParams engine;
};

/// How the box moved.
struct SlidingBlockResult {
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();     ///< of the centre of mass [m]
  Eigen::Vector3d final_velocity = Eigen::Vector3d::Zero();   ///< [m/s]
  Eigen::Vector3d surface_normal = Eigen::Vector3d::UnitZ();  ///< at the start point
};

/// Runs the rig on `terrain` (complete, ≥ 2 × 2 cells; the box must stay on
/// it). Throws InputError for bad setup values, SimulationError when the
/// simulation diverges.
[[nodiscard]] SlidingBlockResult simulateSlidingBlock(const HeightGrid& terrain,
                                                      const SlidingBlockSetup& setup);

}  // namespace foothold
