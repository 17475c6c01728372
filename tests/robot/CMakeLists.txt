foothold_add_test(robot
  SOURCES leg_id_test.cpp hexapod_model_test.cpp hexapod_yaml_test.cpp leg_kinematics_test.cpp
          trunk_pose_test.cpp
  DEPENDS foothold::robot yaml-cpp)
