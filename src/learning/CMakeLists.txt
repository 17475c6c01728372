foothold_add_module(learning
  SOURCES cross_validation.cpp decision_surface.cpp decision_surface_json.cpp
          discretiser.cpp hyperparameter_search.cpp polynomial_basis.cpp prediction_quality.cpp
          sample_set.cpp slip_model.cpp slip_model_json.cpp slip_model_search.cpp coefficient_id.cpp
          learning_curve.cpp shared_variance.cpp tree_ensemble.cpp tree_ensemble_growth.cpp
  DEPENDS foothold::features Eigen3::Eigen
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
# As in the features module: -ffp-contract=off keeps a·b + c as two rounded
# operations (no FMA), so the AVX2 and AVX-512 variants of the column kernels
# (polynomial_basis.cpp) and the scalar evaluate() give bit-identical results;
# the other two flags let GCC vectorise comparisons and std::sqrt. None of
# them changes an IEEE result.
target_compile_options(foothold_learning PRIVATE
  -fno-math-errno -fno-trapping-math -ffp-contract=off)
# Growing boosted trees needs XGBoost, which the full build has
# (footholdXGBoost.cmake); the core alone evaluates and loads trees, and
# TreeEnsemble::grow says why it cannot grow them.
if(TARGET XGBoost::xgboost)
  target_link_libraries(foothold_learning PRIVATE XGBoost::xgboost)
  target_compile_definitions(foothold_learning PRIVATE FOOTHOLD_WITH_XGBOOST=1)
endif()
