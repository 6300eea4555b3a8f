hatchlight_add_gtest(test_tonal_art_map SOURCES tonal_art_map_test.cpp stroke_length_test.cpp
                     tam_windows_test.cpp LIBS hl_tam)
hatchlight_add_gtest(test_style_file SOURCES style_file_test.cpp LIBS hl_style)
hatchlight_add_gtest(test_gaussian_kernel SOURCES gaussian_kernel_test.cpp LIBS hl_tam)
