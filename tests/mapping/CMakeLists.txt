foothold_add_test(mapping
  SOURCES
    heightfield_raycaster_test.cpp
    structured_light_sensor_test.cpp
    elevation_map_test.cpp
    map_evaluation_test.cpp
    mapping_config_test.cpp
    straight_scan_test.cpp
    online_terrain_map_test.cpp
    height_smoothing_test.cpp
    scan_command_test.cpp
  DEPENDS foothold::mapping foothold::grid foothold::core)
