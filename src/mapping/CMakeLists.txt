foothold_add_module(mapping
  SOURCES
    range_noise.cpp
    heightfield_raycaster.cpp
    structured_light_sensor.cpp
    elevation_map.cpp
    map_evaluation.cpp
    straight_scan.cpp
    mapping_config.cpp
    online_terrain_map.cpp
    height_smoothing.cpp
    scan_summary.cpp
  DEPENDS foothold::grid Eigen3::Eigen
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
