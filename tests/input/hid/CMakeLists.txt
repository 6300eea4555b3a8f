hatchlight_add_gtest(test_hid_input
  SOURCES
    test_report_descriptor.cpp
  LIBS hl_hid
  LABELS input)
