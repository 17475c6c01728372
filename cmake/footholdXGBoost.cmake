# XGBoost (Debian's libxgboost-dev) ships no CMake package: this file makes
# the imported target XGBoost::xgboost for the learning module, in the build
# and, installed beside footholdConfig.cmake, for users of the static library.
if(NOT TARGET XGBoost::xgboost)
  find_path(FOOTHOLD_XGBOOST_INCLUDE_DIR xgboost/c_api.h)
  find_library(FOOTHOLD_XGBOOST_LIBRARY xgboost)
  if(NOT FOOTHOLD_XGBOOST_INCLUDE_DIR OR NOT FOOTHOLD_XGBOOST_LIBRARY)
    message(FATAL_ERROR "XGBoost not found: install Debian's libxgboost-dev")
  endif()
  add_library(XGBoost::xgboost UNKNOWN IMPORTED)
  set_target_properties(XGBoost::xgboost PROPERTIES
    IMPORTED_LOCATION "${FOOTHOLD_XGBOOST_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${FOOTHOLD_XGBOOST_INCLUDE_DIR}")
endif()
