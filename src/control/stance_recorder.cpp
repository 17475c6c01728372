#include "foothold/control/stance_recorder.hpp"

#include <utility>

namespace foothold {

StanceRecorder::StanceRecorder(const std::array<Eigen::Vector3d, kLegCount>& start_footholds) {
  for (int l = 0; l < kLegCount; ++l) {
    StanceRecord record;
    record.leg = l;
    record.target = start_footholds[static_cast<std::size_t>(l)];
    open_[static_cast<std::size_t>(l)] = record;
  }
}

void StanceRecorder::track(StanceRecord& record, const FootContacts& contacts, double dt) const {
  const auto l = static_cast<std::size_t>(record.leg);
  if (!contacts.in_contact[l]) return;
  record.sliding += contacts.sliding_velocity[l] * dt;
  if (!record.first_contact.allFinite()) record.first_contact = contacts.point[l];
  record.last_contact = contacts.point[l];
}

void StanceRecorder::handleEvents(std::span<const GaitEvent> events, const FootContacts& contacts,
                                  double dt) {
  for (const GaitEvent& event : events) {
    const auto l = static_cast<std::size_t>(event.leg);
    if (event.kind == GaitEvent::Kind::kLiftOff && open_[l]) {
      StanceRecord record = *open_[l];
      open_[l].reset();
      record.end_time = event.time;
      record.intended_motion = event.intended_motion;
      record.sliding_distance = record.sliding.norm();
      if (record.first_contact.allFinite() && record.last_contact.allFinite()) {
        record.slip_distance = (record.last_contact - record.first_contact).norm();
        if (record.intended_motion >= kMinIntendedMotion) {
          record.slip = record.slip_distance / record.intended_motion;
        }
      }
      closed_.push_back(record);
    } else if (event.kind == GaitEvent::Kind::kTouchDown) {
      StanceRecord record;
      record.leg = event.leg;
      record.start_time = event.time;
      record.coefficients = event.foothold.coefficients;
      record.q = event.foothold.q;
      record.searched = true;
      record.achievable = event.achievable;
      record.ground_contact = event.ground_contact;
      record.target = event.target;
      record.nominal_xy = event.nominal_xy;
      track(record, contacts, dt);
      open_[l] = record;
    }
  }
}

void StanceRecorder::observe(const FootContacts& contacts, double dt) {
  for (auto& record : open_) {
    if (record) track(*record, contacts, dt);
  }
}

std::vector<StanceRecord> StanceRecorder::takeStances() noexcept {
  return std::exchange(closed_, {});
}

}  // namespace foothold
