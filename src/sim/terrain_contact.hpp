// Internal to the sim module: contacts between one body's geom and the
// terrain, with isotropic Coulomb friction.
//
// ODE's friction is a pyramid whose two edges follow dContactFDir1 and the
// direction perpendicular to it; with the default dPlaneSpace directions a
// foot pushed diagonally can hold up to √2·μ·N. To make the
// friction isotropic, fdir1 is aligned, per contact, with
//  1. the tangential slip velocity of the body at the contact point, when it
//     slides (then the friction opposes the motion with exactly μ·N). When it
//     slides faster than friction could stop it within the step (μ·g·h, h the
//     time step), the second pyramid edge, across the motion, gets no
//     friction: kinetic Coulomb friction has no sideways part, and with it a
//     box pushed at 30° to its sliding direction kept sliding straight on.
//     Slower contacts keep both edges, so that the step's solution can stop
//     them under any load inside the friction cone;
//  2. else the tangential friction force this body felt in the previous step
//     (a static contact holds exactly up to μ·N in the direction it is loaded);
//  3. else the downhill direction of the contact plane (the load of gravity);
//  4. else ODE's default (flat ground, no history).
// dContactApprox1 makes mu the Coulomb coefficient, independent of how many
// contact points the collider returns.
#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <array>

namespace foothold::sim_detail {

/// Largest number of contact points kept per body and step.
inline constexpr int kMaxContactsPerBody = 8;

/// Contact surface parameters.
struct ContactSurface {
  double mu = 0.6;           ///< Coulomb coefficient [-]
  double soft_erp = 0.2;     ///< contact error reduction [-]
  double soft_cfm = 1e-5;    ///< contact constraint force mixing [m/N-ish]
  int max_contacts = 3;      ///< contact points per body and step, 1..kMaxContactsPerBody
  double slip_speed = 1e-4;  ///< tangential speed above which a contact counts as sliding [m/s]
  double time_step = 0.001;  ///< the world's step [s]: sets the kinetic-friction speed μ·g·h
};

/// Per-body contact memory, owned by the simulation and kept between steps.
struct BodyContacts {
  std::array<dContact, kMaxContactsPerBody> contacts{};
  std::array<dJointFeedback, kMaxContactsPerBody> feedback{};
  std::array<dJointID, kMaxContactsPerBody> joints{};
  int count = 0;                                         ///< contact joints created this step
  Eigen::Vector3d mean_point = Eigen::Vector3d::Zero();  ///< of this step's contacts [m]
  Eigen::Vector3d mean_normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d load_direction = Eigen::Vector3d::Zero();  ///< last tangential force direction
  bool has_load_direction = false;

  /// Forgets contacts and history (after a reset of the body).
  void clear() noexcept;
};

/// Reads the forces of the previous step's contacts (call after the step and
/// before the group is emptied, or before the next collide with the feedback
/// still valid), then collides `geom` with `terrain` and creates this step's
/// contact joints in `group`, attached to `body` and the static world.
/// Returns the number of contacts.
int collideWithTerrain(dWorldID world, dJointGroupID group, dGeomID terrain, dGeomID geom,
                       dBodyID body, const ContactSurface& surface, BodyContacts& state);

/// Accumulates the force of the contacts created by the last collideWithTerrain
/// into the load direction. Call after dWorldQuickStep and before emptying the group.
void recordContactLoads(BodyContacts& state) noexcept;

}  // namespace foothold::sim_detail
