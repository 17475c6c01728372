// A robot program on the foothold library, without the simulator: the loop a
// walking robot runs, with a stand-in robot behind the RobotSensors /
// RobotCommand boundary (robot/robot_io.hpp).
//
//   sensor frame -> online terrain map <- foot contacts
//                        |
//                 learned foothold scorer -> walking controller -> servos
//                                                 |
//                                          stance recorder (slip)
//
// The stand-in robot is foothold's KinematicRobot (control/kinematic_robot.hpp):
// its servos reach their targets, its trunk is where the controller commands
// it, and a foot is in contact when its sphere reaches the ground. Its range
// sensor is foothold's structured-light sensor model, ray-cast against the
// ground. On a real robot these are the servo bus, the state estimator, the
// foot switches and the camera driver; everything else is the same code.
//
// Usage: example_robot_loop [MODEL.json]   (default: the shipped learned model)
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <random>

#include "foothold/control/kinematic_robot.hpp"
#include "foothold/control/planner_foothold_source.hpp"
#include "foothold/control/stance_recorder.hpp"
#include "foothold/control/standing_pose.hpp"
#include "foothold/control/walking_controller.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/mapping/heightfield_raycaster.hpp"
#include "foothold/mapping/online_terrain_map.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"
#include "foothold/selection/slip_model_planner.hpp"
#include "foothold/terrain/rough_terrain.hpp"
#include "foothold/terrain/terrain_generator.hpp"

#ifndef FOOTHOLD_SOURCE_DIR
#define FOOTHOLD_SOURCE_DIR "."
#endif

namespace {

using namespace foothold;

int run(const char* model_path) {
  const HexapodModel model;  // Ragno (robot/hexapod_model.hpp)
  const GaitParams gait;

  // The ground the robot stands on: 1.6 × 0.6 m of the paper's rough terrain.
  const HeightGrid ground = generateRoughTerrain(terrainGeometry({1.6, 0.6}), {}, /*seed=*/3);
  const Eigen::Vector2d start_xy(0.35, 0.3);
  const auto ground_height = [&ground](const Eigen::Vector2d& xy) {
    return interpolateHeight(ground, xy);
  };
  const double dt = 0.005;  // control period [s]
  KinematicRobot robot(model, ground_height, dt);
  const StandingPose start =
      standingPose(model, ground_height, start_xy, /*yaw=*/0.0, /*trunk_height=*/0.04);

  // Perception: the trunk's camera and the robot's online terrain map.
  const StructuredLightSensor camera(StructuredLightSensorParams{});
  const HeightfieldRaycaster world(ground);  // the stand-in camera's view of the ground
  ElevationMapParams map_params;
  map_params.resolution = ground.resolution();
  map_params.sensor_noise = camera.params().noise;
  OnlineTerrainMap map(map_params, ground.geometry(), start_xy);

  // Decision: the learned slip model, scoring every cell of the window.
  auto scorer = std::make_shared<const SlipModel>(loadSlipModel(model_path));
  SlipModelPlanner selector(scorer);
  // A decision surface would compute K1..K4 from the smoothed heights given
  // last; the slip model, like every other planner, reads the map itself.
  PlannerFootholdSource footholds(model, selector, map.height(), &map.certainty(), &map.inferred(),
                                  &map.coefficientHeight());

  // Control: 0.9 m forward in the tripod gait. The camera looks about 0.25 m
  // ahead of the trunk, so the first steps land on ground it has not seen:
  // there the planner finds nothing acceptable and the leg takes its
  // nominal foothold ("not achievable").
  WalkingController controller(
      model, gait, planBodySteps({{PathSegment::Kind::kForward, 0.9}}, gait), footholds);
  controller.start(robot.set(start.trunk_pose, start.joints));
  StanceRecorder stances(start.footholds);
  for (std::size_t l = 0; l < kLegCount; ++l)
    map.integrateFootContact(start.footholds[l], model.leg().foot.radius);

  std::mt19937_64 noise(1);
  SensorFrame frame;
  double next_frame = 0.0;
  while (!controller.finished() && robot.sensors().time < controller.durationBound()) {
    const RobotSensors& sensors = robot.sensors();
    if (sensors.time >= next_frame) {
      camera.scan(world, sensors.trunk_pose, noise, frame);
      map.integrateFrame(frame.points, frame.camera_position,
                         sensors.trunk_pose.translation().head<2>());
      next_frame += camera.framePeriod();
    }
    map.refresh();
    const RobotCommand& command = controller.update(sensors);
    const FootContacts contacts = robot.contacts();
    stances.handleEvents(controller.events(), contacts, dt);
    for (const GaitEvent& event : controller.events()) {
      const auto l = static_cast<std::size_t>(event.leg);
      if (event.kind == GaitEvent::Kind::kTouchDown && contacts.in_contact[l])
        map.integrateFootContact(contacts.point[l], model.leg().foot.radius);
    }
    robot.step(controller, command);
    stances.observe(robot.contacts(), dt);
  }

  int searched = 0;
  for (const StanceRecord& s : stances.stances())
    searched += s.searched ? 1 : 0;
  const Eigen::Vector3d end = robot.sensors().trunk_pose.translation();
  std::printf(
      "walked from x = %.3f to %.3f m in %.2f s: %zu stances (%d searched), "
      "%d steps not achievable\n",
      start_xy.x(), end.x(), robot.sensors().time, stances.stances().size(), searched,
      controller.stepsNotAchievable());
  if (!controller.finished()) {
    std::fprintf(stderr, "the walk did not finish\n");
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const char* model_path = argc > 1 ? argv[1] : FOOTHOLD_SOURCE_DIR "/models/learned.json";
  try {
    return run(model_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_robot_loop: %s\n", e.what());
    return 2;
  }
}
