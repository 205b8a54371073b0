# scenes/: city meshes, scene files, the Embree world (simulation side; may see the truth).
# CGAL, assimp and Embree stay inside a few .cc files behind plain headers.
canyon_library(canyon_scenes
  SOURCES
    mesh.cc
    embree_world.cc
    mesh_io.cc
    mesh_writers.cc
    mesh_ply_reader.cc
    mesh_check.cc
    mesh_footprint.cc
    planar_patches.cc
    sky_view.cc
    city_model.cc
    city_geometry.cc
    city_footprints.cc
    city_layout.cc
    city_heights.cc
    city_crowns.cc
    city_vehicles.cc
    city_builder.cc
    scene_loader.cc
    scene_metrics.cc
    scene_embedded.cc
  DEPS canyon_core canyon_sim Eigen3::Eigen
  PRIVATE_DEPS embree assimp::assimp CGAL::CGAL nlohmann_json::nlohmann_json
)

# The default scene embedded into the binary (scenes/scene_embedded.h): the YAML text becomes a
# raw string literal in a generated header; editing the YAML re-runs the configure step.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/urban_canyon_1.yaml CANYON_DEFAULT_SCENE_TEXT)
configure_file(embedded_default_scene.h.in
               ${CMAKE_BINARY_DIR}/generated/scenes/embedded_default_scene.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/data/urban_canyon_1.yaml)
