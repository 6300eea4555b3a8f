# What every pass is given: the frame view, the G-buffer's inputs, screen bounds, the scene's
# meshes on the GPU. Below shadows/, npr/ and frame/, so techniques and passes share it.
add_library(hl_view STATIC gpu_scene.cpp)
hatchlight_layer(hl_view)
target_link_libraries(hl_view PUBLIC hl_gl hl_scene glm::glm)
