foothold_add_module(robot
  SOURCES leg_id.cpp hexapod_model.cpp hexapod_yaml.cpp leg_kinematics.cpp trunk_pose.cpp
  DEPENDS foothold::core Eigen3::Eigen)
