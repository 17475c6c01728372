foothold_add_module(selection
  SOURCES baseline_planners.cpp exclusion_reason.cpp foothold_planner.cpp surface_planner.cpp
          planner_spec.cpp score_table.cpp slip_model_planner.cpp window_search.cpp
  DEPENDS foothold::learning foothold::features)
# The selector's per-cell pass is compiled for several instruction sets
# (surface_planner.cpp); -ffp-contract=off (no FMA) keeps Q = P + k·K4
# bit-identical in every variant. See src/learning/CMakeLists.txt.
target_compile_options(foothold_selection PRIVATE
  -fno-math-errno -fno-trapping-math -ffp-contract=off)
