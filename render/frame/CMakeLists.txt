# Pass invalidation and frame statistics: pure logic of the frame.
add_library(hl_frame_logic STATIC pass_invalidation.cpp frame_stats.cpp)
hatchlight_layer(hl_frame_logic)
target_link_libraries(hl_frame_logic PUBLIC hl_control spdlog::spdlog)

# The frame: the controls resolved into each layer's typed settings (frame_settings), render
# targets, the G-buffer pass, the plate pass and the renderer that runs a technique and the
# look's passes in order.
add_library(hl_frame STATIC frame_settings.cpp render_targets.cpp gbuffer_pass.cpp renderer.cpp
                            plate_composite_pass.cpp reflection_view.cpp mirror_composite_pass.cpp)
hatchlight_layer(hl_frame)
target_link_libraries(hl_frame PUBLIC hl_frame_logic hl_shadows hl_npr hl_view hl_gl hl_scene
                      hl_control PRIVATE spdlog::spdlog)
