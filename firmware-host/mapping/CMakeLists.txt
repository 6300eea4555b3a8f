# hl_mapping: input events -> absolute control updates, configured by inputd.toml. Pure.
add_library(hl_mapping mapping.cpp)
hatchlight_layer(hl_mapping)
target_link_libraries(hl_mapping PUBLIC hl_control hl_toml)
