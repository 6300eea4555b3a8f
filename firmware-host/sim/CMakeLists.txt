# hl_sim: timeline reader and player, the scripted input for headless demos and tests. Pure.
add_library(hl_sim timeline.cpp timeline_player.cpp)
hatchlight_layer(hl_sim)
target_link_libraries(hl_sim PUBLIC hl_mapping hl_control)
