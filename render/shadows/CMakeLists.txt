# The shadow techniques, one unit each, and what they share (light depth maps, frustum fit,
# Poisson discs, shadow-volume geometry). A technique knows gl, scene and view, never npr/.
add_library(hl_shadows STATIC
  light_frustum_fit.cpp
  poisson_disc.cpp
  shadow_map_technique.cpp
  light_depth_map.cpp
  light_cube_depth_map.cpp
  pcss_technique.cpp
  area_samples.cpp
  area_light_technique.cpp
  edge_adjacency.cpp
  shadow_volume_geometry.cpp
  near_clip_volume.cpp
  shadow_volume_casters.cpp
  shadow_volume_technique.cpp
  one_sided_casters.cpp
  scene_preparation.cpp
  planar_receivers.cpp
  planar_technique.cpp
  technique_registry.cpp
  unshadowed_technique.cpp)
hatchlight_layer(hl_shadows)
target_link_libraries(hl_shadows PUBLIC hl_view hl_gl hl_scene hl_control PRIVATE spdlog::spdlog)
