add_library(els_world STATIC
  arm_world.cc attributes.cc box.cc bullet_objects.cc scene.cc generator.cc scene_json.cc clevr.cc intersection.cc physics.cc affordance.cc imagination.cc relations.cc robot.cc size_model.cc where_model.cc)
els_includes(els_world world)
target_link_libraries(els_world
  PUBLIC els_lang Eigen3::Eigen
  PRIVATE CGAL::CGAL els_bullet nlohmann_json::nlohmann_json PkgConfig::URDFDOM)
# CGAL stays inside intersection.cc; its headers are heavy, so keep them out of the rest.
