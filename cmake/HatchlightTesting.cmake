find_package(GTest REQUIRED)
include(GoogleTest)

# hatchlight_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l1 l2])
function(hatchlight_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HATCHLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HATCHLIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    HATCHLIGHT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()
