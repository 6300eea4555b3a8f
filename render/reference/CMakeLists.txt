# The exact reference: a BVH ray caster over the scene's world-space triangles. Pure CPU:
# no GL, no platform (docs/architecture.md).
add_library(hl_reference STATIC
  ray_triangle.cpp
  bvh.cpp
  world_triangles.cpp
  area_sampling.cpp
  light_visibility.cpp
  sprite_cutouts.cpp
  parallel_tiles.cpp
  visibility_image.cpp
  reflection_image.cpp
  scene_view.cpp
  scene_export.cpp)
hatchlight_layer(hl_reference)
target_link_libraries(hl_reference PUBLIC hl_scene hl_control glm::glm Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog)
# Exact shared-edge tests need a*b+c rounded twice: no fused multiply-add (aarch64 GCC fuses
# by default, which lets rays leak through shared edges).
target_compile_options(hl_reference PRIVATE -ffp-contract=off)
# Compiled on its own: its class's private BuildItem holds a file-local Box, which GCC
# (-Wsubobject-linkage) refuses to accept from a file that a unity file includes.
set_source_files_properties(bvh.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# The --scene/--set/--width/--height options `reference`, `export` and `bench` share.
add_library(hl_scene_view_cli STATIC scene_view_cli.cpp)
target_link_libraries(hl_scene_view_cli PUBLIC hl_reference CLI11::CLI11 PRIVATE spdlog::spdlog)
