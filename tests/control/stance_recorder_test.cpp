#include "foothold/control/stance_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace foothold {
namespace {

std::array<Eigen::Vector3d, kLegCount> startFootholds() {
  std::array<Eigen::Vector3d, kLegCount> f{};
  for (int l = 0; l < kLegCount; ++l)
    f[static_cast<std::size_t>(l)] = Eigen::Vector3d(0.1 * l, 0.0, 0.0);
  return f;
}

FootContacts contactsAt(int leg, const Eigen::Vector3d& point,
                        const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero()) {
  FootContacts c;
  const auto l = static_cast<std::size_t>(leg);
  c.in_contact[l] = true;
  c.point[l] = point;
  c.sliding_velocity[l] = velocity;
  return c;
}

GaitEvent touchDown(int leg, double time, double k1) {
  GaitEvent e;
  e.kind = GaitEvent::Kind::kTouchDown;
  e.leg = leg;
  e.time = time;
  e.foothold.found = true;
  e.foothold.coefficients = {k1, 0.2, 0.3, 0.4};
  e.foothold.q = 0.7;
  e.target = Eigen::Vector3d(1.0, 2.0, 0.05);
  return e;
}

GaitEvent liftOff(int leg, double time, double intended_motion) {
  GaitEvent e;
  e.kind = GaitEvent::Kind::kLiftOff;
  e.leg = leg;
  e.time = time;
  e.intended_motion = intended_motion;
  return e;
}

TEST(StanceRecorder, SlipIsTheContactDisplacementOverTheIntendedMotion) {
  StanceRecorder recorder(startFootholds());
  const double dt = 0.01;
  const std::vector<GaitEvent> down{touchDown(2, 1.0, 0.1)};
  recorder.handleEvents(down, contactsAt(2, {1.0, 2.0, 0.05}, {0.5, 0.0, 0.0}), dt);
  // The foot slides 3 cm along y in 4 steps while the body moves 10 cm.
  for (int k = 1; k <= 4; ++k)
    recorder.observe(contactsAt(2, {1.0, 2.0 + 0.0075 * k, 0.05}, {0.5, 0.0, 0.0}), dt);
  const std::vector<GaitEvent> up{liftOff(2, 1.5, 0.1)};
  recorder.handleEvents(up, FootContacts{}, dt);

  ASSERT_EQ(recorder.stances().size(), 1U);
  const StanceRecord& s = recorder.stances()[0];
  EXPECT_EQ(s.leg, 2);
  EXPECT_DOUBLE_EQ(s.start_time, 1.0);
  EXPECT_DOUBLE_EQ(s.end_time, 1.5);
  EXPECT_TRUE(s.searched);
  EXPECT_DOUBLE_EQ(s.coefficients.k1, 0.1);
  EXPECT_DOUBLE_EQ(s.q, 0.7);
  EXPECT_NEAR(s.slip_distance, 0.03, 1e-12);
  EXPECT_NEAR(s.slip, 0.3, 1e-12);
  // Five observations of 0.5 m/s over 10 ms each.
  EXPECT_NEAR(s.sliding_distance, 0.025, 1e-12);
}

TEST(StanceRecorder, StartStancesCloseWithoutASearchAndStandingHasNoSlipRatio) {
  StanceRecorder recorder(startFootholds());
  recorder.observe(contactsAt(4, {0.4, 0.0, 0.0}), 0.01);
  recorder.observe(contactsAt(4, {0.4, 0.001, 0.0}), 0.01);
  // 4 mm of intended motion: below the 5 mm of a walking stance.
  const std::vector<GaitEvent> up{liftOff(4, 0.2, 0.004)};
  recorder.handleEvents(up, FootContacts{}, 0.01);
  ASSERT_EQ(recorder.stances().size(), 1U);
  const StanceRecord& s = recorder.stances()[0];
  EXPECT_FALSE(s.searched);
  EXPECT_TRUE(std::isnan(s.coefficients.k1));
  EXPECT_DOUBLE_EQ(s.target.x(), 0.4);
  EXPECT_NEAR(s.slip_distance, 0.001, 1e-12);
  EXPECT_TRUE(std::isnan(s.slip));
}

TEST(StanceRecorder, AFootThatNeverTouchedHasNoSlip) {
  StanceRecorder recorder(startFootholds());
  const std::vector<GaitEvent> down{touchDown(0, 1.0, 0.1)};
  recorder.handleEvents(down, FootContacts{}, 0.01);
  recorder.observe(FootContacts{}, 0.01);
  const std::vector<GaitEvent> up{liftOff(0, 1.2, 0.1)};
  recorder.handleEvents(up, FootContacts{}, 0.01);
  ASSERT_EQ(recorder.stances().size(), 1U);
  EXPECT_TRUE(std::isnan(recorder.stances()[0].slip_distance));
  EXPECT_TRUE(std::isnan(recorder.stances()[0].slip));
  const std::vector<StanceRecord> taken = recorder.takeStances();
  EXPECT_EQ(taken.size(), 1U);
  EXPECT_TRUE(recorder.stances().empty());
}

TEST(StanceRecorder, ALiftOffOfALegWithoutAnOpenStanceIsIgnored) {
  StanceRecorder recorder(startFootholds());
  const std::vector<GaitEvent> twice{liftOff(1, 0.5, 0.1), liftOff(1, 0.6, 0.1)};
  recorder.handleEvents(twice, FootContacts{}, 0.01);
  EXPECT_EQ(recorder.stances().size(), 1U);
}

}  // namespace
}  // namespace foothold
