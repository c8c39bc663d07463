# Campaigns: system evaluation, journal, ask/tell engine, results, report
# (owner: campaign).
add_library(mfal_campaign STATIC
  campaign.cpp
  system.cpp
  journal.cpp
  engine.cpp
  evaluation_pool.cpp
  model_step.cpp
  tree_surrogate.cpp
  results.cpp
  progress.cpp
  runner.cpp
  svg_plot.cpp
  report.cpp)
target_link_libraries(mfal_campaign PUBLIC mfal_common mfal_config mfal_plugin_host mfal_model mfal_acquisition_opt)
find_package(Threads REQUIRED)
target_link_libraries(mfal_campaign PRIVATE Threads::Threads)

# Evaluations on MPI ranks: optional, the rest of the build is the same
# without MPI (then `mfal run` under mpirun runs K independent copies).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(mfal_campaign_mpi STATIC mpi_workers.cpp)
  target_link_libraries(mfal_campaign_mpi PUBLIC mfal_campaign MPI::MPI_CXX)
  target_compile_definitions(mfal_campaign_mpi INTERFACE MFAL_HAVE_MPI)
  message(STATUS "mfal: MPI found (${MPI_CXX_LIBRARIES}): mpirun -n K mfal run spreads evaluations over the ranks")
else()
  message(STATUS "mfal: MPI not found: no MPI evaluation workers")
endif()
