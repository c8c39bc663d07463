# Gaussian processes: kernels, GP regression, AR1 multi-fidelity GP (exact and
# sparse), fitting, and the host side of the SDK model API.
add_library(mfal_model STATIC
  kernel.cpp
  cholesky.cpp
  ar1_prior.cpp
  surrogate.cpp
  multifidelity_gp.cpp
  model_api.cpp
  likelihood.cpp
  box_lbfgs.cpp
  fit_objective.cpp
  fit.cpp
  refit_gain.cpp
  model_data.cpp
  pivoted_cholesky.cpp
  sparse_gp.cpp
  grown_factor.cpp
  fit_subset.cpp
  level_scale_choice.cpp
  level_cut.cpp)
target_link_libraries(mfal_model PUBLIC mfal_common mfal::sdk Eigen3::Eigen NLopt::nlopt)
