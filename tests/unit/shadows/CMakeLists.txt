# Shadow-volume geometry on the CPU: edge adjacency, silhouettes, volume meshes, the
# near-plane clip volume. No GL context needed.
hatchlight_add_gtest(test_edge_adjacency SOURCES edge_adjacency_test.cpp LIBS hl_frame)
hatchlight_add_gtest(test_shadow_volume_geometry SOURCES shadow_volume_geometry_test.cpp
                     near_clip_volume_test.cpp LIBS hl_frame)
hatchlight_add_gtest(test_one_sided_casters SOURCES one_sided_casters_test.cpp LIBS hl_frame)
