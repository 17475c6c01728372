foothold_add_test(learning
  SOURCES cross_validation_test.cpp decision_surface_test.cpp
          discretiser_test.cpp hyperparameter_search_test.cpp learning_cli_test.cpp
          learning_curve_test.cpp shared_variance_test.cpp
          polynomial_basis_test.cpp prediction_quality_test.cpp ridge_fit_test.cpp
          sample_set_test.cpp slip_model_search_test.cpp slip_model_test.cpp coefficient_id_test.cpp
          tree_ensemble_test.cpp
  DEPENDS foothold::learning nlohmann_json::nlohmann_json XGBoost::xgboost)
