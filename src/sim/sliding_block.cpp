#include "foothold/sim/sliding_block.hpp"

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <string>

#include "foothold/core/error.hpp"
#include "foothold/sim/ode_runtime.hpp"
#include "ode_runtime_internal.hpp"
#include "ode_terrain.hpp"
#include "terrain_contact.hpp"

namespace foothold {
namespace {

// The box starts 10 µm into the surface, so that its contacts act from the
// first step: started above it, the box falls freely for one step, and with
// a long step (the default 1/150 s) that first step alone moves it
// 0.1–0.2 mm before friction can act — a start-up artefact, not friction.
constexpr double kStartOverlap = 1e-5;  // [m]

Eigen::Vector3d toEigen(const dReal* v) {
  return {v[0], v[1], v[2]};
}

// Owns the ODE objects of one rig run.
struct Rig {
  dWorldID world = dWorldCreate();
  std::optional<sim_detail::WorldThreading> threading{std::in_place, world};
  dJointGroupID group = dJointGroupCreate(0);
  dGeomID geom = nullptr;
  ~Rig() {
    threading.reset();  // detach before the world goes
    if (geom != nullptr) dGeomDestroy(geom);
    dJointGroupDestroy(group);
    dWorldDestroy(world);
  }
  Rig() = default;
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;
};

}  // namespace

SlidingBlockResult simulateSlidingBlock(const HeightGrid& terrain, const SlidingBlockSetup& s) {
  if (!(s.size.allFinite() && s.size.minCoeff() > 0.0)) {
    throw InputError("sliding block: size must be positive");
  }
  if (!(std::isfinite(s.foot_radius) && s.foot_radius > 0.0)) {
    throw InputError("sliding block: foot_radius must be > 0");
  }
  if (!(std::isfinite(s.mass) && s.mass > 0.0)) throw InputError("sliding block: mass must be > 0");
  if (!(std::isfinite(s.friction) && s.friction > 0.0)) {
    throw InputError("sliding block: friction must be > 0");
  }
  if (!(std::isfinite(s.duration) && s.duration > 0.0)) {
    throw InputError("sliding block: duration must be > 0");
  }
  if (s.max_contacts < 1 || s.max_contacts > sim_detail::kMaxContactsPerBody) {
    throw InputError("sliding block: max_contacts must be in 1..8");
  }
  if (!s.push.allFinite() || !s.start_xy.allFinite() || !std::isfinite(s.yaw)) {
    throw InputError("sliding block: push, start_xy and yaw must be finite");
  }
  s.engine.validate();
  prepareOdeForThisThread();

  sim_detail::OdeTerrain field(terrain);
  // Surface normal at the start from the simulated surface's slope.
  const double h = 0.25 * terrain.resolution();
  const Eigen::Vector2d p = s.start_xy;
  const double dzdx = (field.surfaceHeight(p + Eigen::Vector2d(h, 0)) -
                       field.surfaceHeight(p - Eigen::Vector2d(h, 0))) /
                      (2 * h);
  const double dzdy = (field.surfaceHeight(p + Eigen::Vector2d(0, h)) -
                       field.surfaceHeight(p - Eigen::Vector2d(0, h))) /
                      (2 * h);
  const double z0 = field.surfaceHeight(p);
  if (!std::isfinite(z0) || !std::isfinite(dzdx) || !std::isfinite(dzdy)) {
    throw InputError("sliding block: start_xy is not on the terrain");
  }
  const Eigen::Vector3d normal = Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized();

  // Box frame: z along the normal, x the yawed horizontal direction laid into the plane.
  const Eigen::Vector3d heading(std::cos(s.yaw), std::sin(s.yaw), 0.0);
  const Eigen::Vector3d x = (heading - heading.dot(normal) * normal).normalized();
  Eigen::Matrix3d frame;
  frame.col(0) = x;
  frame.col(1) = normal.cross(x);
  frame.col(2) = normal;
  const bool foot = s.body == SlidingBody::kFoot;
  const double half_height = foot ? s.foot_radius : 0.5 * s.size.z();
  const Eigen::Vector3d centre =
      Eigen::Vector3d(p.x(), p.y(), z0) + normal * (half_height - kStartOverlap);

  Rig rig;
  dWorldSetGravity(rig.world, 0.0, 0.0, -9.81);
  dWorldSetERP(rig.world, s.engine.erp);
  dWorldSetCFM(rig.world, s.engine.cfm);
  dWorldSetQuickStepNumIterations(rig.world, s.engine.solver_iterations);
  dWorldSetQuickStepW(rig.world, s.engine.solver_relaxation);
  dWorldSetAutoDisableFlag(rig.world, 0);
  dWorldSetContactSurfaceLayer(rig.world, 0.0);
  dBodyID body = dBodyCreate(rig.world);
  dMass mass;
  if (foot) {
    // A foot at the end of a rigid leg slides; it does not roll: an inertia
    // 10⁶ times a sphere's keeps it from turning (clamping its angular speed
    // after each step would not: the step's solution would still roll it).
    dMassSetSphereTotal(&mass, s.mass, s.foot_radius);
    for (int k : {0, 5, 10})
      mass.I[k] *= 1e6;
  } else {
    dMassSetBoxTotal(&mass, s.mass, s.size.x(), s.size.y(), s.size.z());
  }
  dBodySetMass(body, &mass);
  dBodySetPosition(body, centre.x(), centre.y(), centre.z());
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j)
      r[i * 4 + j] = j < 3 ? frame(i, j) : 0.0;
  }
  dBodySetRotation(body, r);
  if (foot) {
    rig.geom = dCreateSphere(nullptr, s.foot_radius);
  } else {
    rig.geom = dCreateBox(nullptr, s.size.x(), s.size.y(), s.size.z());
  }
  dGeomSetBody(rig.geom, body);

  sim_detail::ContactSurface surface;
  surface.mu = s.friction;
  surface.soft_erp = s.engine.contact_erp;
  surface.soft_cfm = s.engine.contact_cfm;
  surface.time_step = s.engine.time_step;
  surface.max_contacts = s.max_contacts;
  sim_detail::BodyContacts contacts;
  std::uint32_t random_state = 1;

  const long steps = std::lround(s.duration / s.engine.time_step);
  for (long k = 0; k < steps; ++k) {
    dBodyAddForce(body, s.push.x(), s.push.y(), s.push.z());
    sim_detail::collideWithTerrain(rig.world, rig.group, field.geom(), rig.geom, body, surface,
                                   contacts);
    {
      sim_detail::OdeRandomScope random(random_state);
      // The same solver as the robot's, so the rig tests the friction the robot walks with.
      if (s.engine.direct_solver) {
        dWorldStep(rig.world, s.engine.time_step);
      } else {
        dWorldQuickStep(rig.world, s.engine.time_step);
      }
    }
    sim_detail::recordContactLoads(contacts);
    dJointGroupEmpty(rig.group);
    const Eigen::Vector3d v = toEigen(dBodyGetLinearVel(body));
    if (!v.allFinite() || v.norm() > s.engine.max_linear_speed) {
      throw SimulationError("sliding block diverged at step " + std::to_string(k));
    }
  }
  SlidingBlockResult result;
  result.displacement = toEigen(dBodyGetPosition(body)) - centre;
  result.final_velocity = toEigen(dBodyGetLinearVel(body));
  result.surface_normal = normal;
  return result;
}

}  // namespace foothold
