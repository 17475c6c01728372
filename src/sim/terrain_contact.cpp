#include "terrain_contact.hpp"

#include <algorithm>
#include <cmath>

namespace foothold::sim_detail {
namespace {

Eigen::Vector3d toEigen(const dReal* v) {
  return {v[0], v[1], v[2]};
}

// Unit vector along the component of `v` tangential to unit normal `n`, or
// zero when that component is shorter than `min_length`.
Eigen::Vector3d tangentDirection(const Eigen::Vector3d& v, const Eigen::Vector3d& n,
                                 double min_length) {
  const Eigen::Vector3d t = v - v.dot(n) * n;
  const double length = t.norm();
  if (!(length > min_length)) return Eigen::Vector3d::Zero();
  return t / length;
}

}  // namespace

void BodyContacts::clear() noexcept {
  count = 0;
  mean_point.setZero();
  mean_normal = Eigen::Vector3d::UnitZ();
  load_direction.setZero();
  has_load_direction = false;
}

void recordContactLoads(BodyContacts& state) noexcept {
  if (state.count == 0) {
    state.has_load_direction = false;
    return;
  }
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (int k = 0; k < state.count; ++k)
    force += toEigen(state.feedback[k].f1);
  const Eigen::Vector3d direction = tangentDirection(force, state.mean_normal, 1e-6);
  state.has_load_direction = direction.squaredNorm() > 0.0;
  if (state.has_load_direction) state.load_direction = direction;
}

int collideWithTerrain(dWorldID world, dJointGroupID group, dGeomID terrain, dGeomID geom,
                       dBodyID body, const ContactSurface& surface, BodyContacts& state) {
  const int wanted = std::clamp(surface.max_contacts, 1, kMaxContactsPerBody);
  const int found = dCollide(geom, terrain, wanted, &state.contacts[0].geom, sizeof(dContact));
  state.count = 0;
  if (found <= 0) return 0;

  // Faster than this, friction at 1 g of load cannot stop the contact within one step.
  const double kinetic_speed = std::max(surface.slip_speed, surface.mu * 9.81 * surface.time_step);
  Eigen::Vector3d point_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < found; ++k) {
    dContact& contact = state.contacts[static_cast<std::size_t>(k)];
    const Eigen::Vector3d n = toEigen(contact.geom.normal);
    const Eigen::Vector3d p = toEigen(contact.geom.pos);
    point_sum += p;
    normal_sum += n;

    // Friction direction by the priority of the header comment.
    dVector3 velocity;
    dBodyGetPointVel(body, p.x(), p.y(), p.z(), velocity);
    Eigen::Vector3d fdir = tangentDirection(toEigen(velocity), n, surface.slip_speed);
    const bool sliding = fdir.squaredNorm() > 0.0 &&
                         tangentDirection(toEigen(velocity), n, kinetic_speed).squaredNorm() > 0.0;
    if (fdir.squaredNorm() == 0.0 && state.has_load_direction) {
      fdir = tangentDirection(state.load_direction, n, 1e-6);
    }
    if (fdir.squaredNorm() == 0.0) fdir = tangentDirection(-Eigen::Vector3d::UnitZ(), n, 1e-6);

    contact.surface = dSurfaceParameters{};
    contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    contact.surface.mu = surface.mu;
    contact.surface.soft_erp = surface.soft_erp;
    contact.surface.soft_cfm = surface.soft_cfm;
    if (sliding) {
      // Kinetic Coulomb friction is μ·N against the motion and nothing across
      // it; ODE's second pyramid edge would hold up to another μ·N sideways.
      contact.surface.mode |= dContactMu2;
      contact.surface.mu2 = 0.0;
    }
    if (fdir.squaredNorm() > 0.0) {
      contact.surface.mode |= dContactFDir1;
      contact.fdir1[0] = fdir.x();
      contact.fdir1[1] = fdir.y();
      contact.fdir1[2] = fdir.z();
      contact.fdir1[3] = 0.0;
    }
    dJointID joint = dJointCreateContact(world, group, &contact);
    dJointAttach(joint, body, nullptr);
    dJointSetFeedback(joint, &state.feedback[static_cast<std::size_t>(k)]);
    state.joints[static_cast<std::size_t>(k)] = joint;
  }
  state.count = found;
  state.mean_point = point_sum / found;
  const double normal_length = normal_sum.norm();
  state.mean_normal =
      normal_length > 0.0 ? Eigen::Vector3d(normal_sum / normal_length) : Eigen::Vector3d::UnitZ();
  return found;
}

}  // namespace foothold::sim_detail
