add_library(els_control STATIC ik.cc ilqr.cc kinematic_chain.cc)
target_link_libraries(els_control
  PUBLIC els_world els_lang Eigen3::Eigen
  PRIVATE NLopt::nlopt)
