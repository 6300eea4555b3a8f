hatchlight_add_gtest(input_mapping_test SOURCES mapping_test.cpp LIBS hl_mapping LABELS input)
