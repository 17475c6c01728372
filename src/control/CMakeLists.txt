set(control_sources gait_params.cpp walk_path.cpp foothold_source.cpp
    standing_pose.cpp stance_recorder.cpp trunk_clearance.cpp foothold_pitch.cpp
    walking_controller.cpp
    kinematic_robot.cpp)
set(control_depends foothold::robot foothold::features foothold::grid Eigen3::Eigen)
# The adapter to the selection module's planners is built when that module is.
if(TARGET foothold_selection)
  list(APPEND control_sources planner_foothold_source.cpp)
  list(APPEND control_depends foothold::selection)
endif()
foothold_add_module(control
  SOURCES ${control_sources}
  DEPENDS ${control_depends})
