# Gaussian-process core: kernels, GP / AR1 posterior, fitting, host model API.
mfal_add_test(mfal_test_model
  SOURCES test_kernel.cpp test_gp.cpp test_likelihood.cpp test_fit.cpp test_fit_edges.cpp test_box_lbfgs.cpp test_model_api.cpp test_refit_gain.cpp
          test_batch_predictions.cpp test_level_scale.cpp
  LINK mfal_model
  LABELS model)
mfal_add_test(mfal_test_level_cut
  SOURCES test_level_cut.cpp test_level_cut_calibrated.cpp
  LINK mfal_model
  LABELS model)
mfal_add_test(mfal_test_model_cli
  SOURCES test_cli.cpp
  LINK nlohmann_json::nlohmann_json
  LABELS model
  CLI)
mfal_add_test(mfal_test_sparse_model
  SOURCES test_sparse_gp.cpp test_appended.cpp
  LINK mfal_model
  LABELS model)
