# tests/scenes/: the scenes library (meshes, Embree world, import/export, checks, city builder).
# One canyon_test call per unit.
canyon_test(embree_world_test SOURCES embree_world_test.cc DEPS canyon_scenes)
canyon_test(mesh_io_test SOURCES mesh_io_test.cc DEPS canyon_scenes)
canyon_test(mesh_check_test SOURCES mesh_check_test.cc DEPS canyon_scenes)
canyon_test(planar_patches_test SOURCES planar_patches_test.cc DEPS canyon_scenes)
canyon_test(sky_view_test SOURCES sky_view_test.cc DEPS canyon_scenes)
canyon_test(scene_config_test SOURCES scene_config_test.cc DEPS canyon_core)
canyon_test(city_builder_test SOURCES city_builder_test.cc DEPS canyon_scenes canyon_sim)
canyon_test(scene_loader_test SOURCES scene_loader_test.cc DEPS canyon_scenes)
canyon_test(scene_cli_test SOURCES scene_cli_test.cc DEPS nlohmann_json::nlohmann_json)
add_dependencies(scene_cli_test canyon)
canyon_test(scene_metrics_test SOURCES scene_metrics_test.cc DEPS canyon_scenes)
canyon_test(city_footprints_test SOURCES city_footprints_test.cc DEPS canyon_scenes)
