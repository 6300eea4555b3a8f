# PNG and PFM files, written atomically.
add_library(hl_image STATIC image_files.cpp)
hatchlight_layer(hl_image)
target_link_libraries(hl_image PRIVATE PNG::PNG)
