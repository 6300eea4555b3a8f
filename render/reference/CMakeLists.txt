# The exact reference: a BVH ray caster over the scene's world-space triangles. Pure CPU:
# no GL, no platform (DESIGN.md's dependency rules).
add_library(hl_reference STATIC
  ray_triangle.cpp
  bvh.cpp
  world_triangles.cpp
  area_sampling.cpp
  light_visibility.cpp
  parallel_tiles.cpp
  visibility_image.cpp
  scene_view.cpp
  scene_export.cpp)
target_include_directories(hl_reference PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_reference PUBLIC hl_scene hl_control glm::glm Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog)
# Exact shared-edge tests need a*b+c rounded twice: no fused multiply-add (aarch64 GCC fuses
# by default, which lets rays leak through shared edges).
target_compile_options(hl_reference PRIVATE -ffp-contract=off)

# `hatchlight reference` and `hatchlight export`.
add_library(hl_reference_command STATIC
  scene_view_cli.cpp
  ../app/reference_command.cpp
  ../app/export_command.cpp)
target_include_directories(hl_reference_command PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_reference_command PUBLIC CLI11::CLI11 hl_reference hl_image hl_scene
                      hl_control PRIVATE spdlog::spdlog)
