add_library(els_control STATIC arm_props.cc grasp.cc ik.cc ilqr.cc instruction.cc kinematic_chain.cc learned_dynamics.cc placement.cc reach.cc table_perception.cc table_world.cc tool_control.cc)
els_includes(els_control control)
target_link_libraries(els_control
  PUBLIC els_vision els_world els_lang Eigen3::Eigen
  PRIVATE NLopt::nlopt)
