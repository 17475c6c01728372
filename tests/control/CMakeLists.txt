foothold_add_test(control
  SOURCES gait_params_test.cpp walk_path_test.cpp foothold_source_test.cpp
          standing_pose_test.cpp stance_recorder_test.cpp walking_controller_test.cpp
          foothold_pitch_test.cpp
  DEPENDS foothold::control foothold::selection foothold::robot foothold::features foothold::grid)
