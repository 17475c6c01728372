foothold_add_test(viewer
  SOURCES walk_recording_test.cpp render_command_test.cpp view_command_test.cpp
          orbit_camera_test.cpp scenario_images_test.cpp
  DEPENDS foothold::viewer foothold::experiments foothold::terrain foothold::grid ZLIB::ZLIB)
