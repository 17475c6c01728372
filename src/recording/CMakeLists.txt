# Walk recordings (docs/recording.md): plain data and their gzip'd binary
# file. Below both the walk runner that writes them and the viewer that
# reads them, so a replay viewer links neither the simulator nor the
# experiments.
foothold_add_module(recording
  SOURCES walk_recording.cpp
  DEPENDS foothold::robot foothold::grid foothold::core Eigen3::Eigen
  PRIVATE_DEPENDS ZLIB::ZLIB)
