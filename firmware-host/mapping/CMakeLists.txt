# hl_mapping: input events -> absolute control updates, configured by inputd.toml. Pure.
add_library(hl_mapping mapping.cpp)
target_include_directories(hl_mapping PUBLIC ${PROJECT_SOURCE_DIR}/firmware-host)
target_link_libraries(hl_mapping PUBLIC hl_control hl_toml)
