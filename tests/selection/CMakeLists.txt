foothold_add_test(selection
  SOURCES allocation_test.cpp baseline_planners_test.cpp surface_planner_test.cpp
          score_cli_test.cpp score_table_test.cpp
          surface_planner_reference_test.cpp slip_model_planner_test.cpp
  DEPENDS foothold::selection foothold::grid)
