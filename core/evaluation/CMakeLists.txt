# Evaluations behind one interface (evaluator.hpp): in this process, or in
# worker processes that survive crashes and hangs (owner: reliability).
add_library(mfal_evaluation STATIC
  evaluator.cpp
  in_process.cpp)
target_link_libraries(mfal_evaluation PUBLIC mfal_campaign_system)
