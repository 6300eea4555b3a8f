# PNG and PFM files, written atomically (no temporary file left by SIGINT/SIGTERM).
add_library(hl_image STATIC image_files.cpp temporary_files.cpp)
hatchlight_layer(hl_image)
target_link_libraries(hl_image PRIVATE PNG::PNG)
