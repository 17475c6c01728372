foothold_add_module(selection
  SOURCES baseline_planners.cpp exclusion_reason.cpp foothold_planner.cpp foothold_selector.cpp
          score_table.cpp window_search.cpp
  DEPENDS foothold::learning foothold::features)
