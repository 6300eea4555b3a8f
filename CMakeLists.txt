cmake_minimum_required(VERSION 3.25)
project(hatchlight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# Unity builds: each target's sources compiled up to 8 to a file, about half the CPU time of one
# by one (hl_scene: 27.5 s one by one, 12.8 s as unity files; hl_control 14.0 s and 7.4 s;
# measured one after the other), and CI builds everything twice. So a name at file scope must be
# unique within its target, which keeps copies apart too: the build names any clash.
# -DCMAKE_UNITY_BUILD=OFF builds file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
# gold links the ~130 programs and test executables in half of ld.bfd's time (test_look: 2.5 s
# with bfd, 1.0 s with gold, measured one after the other), which CI pays twice.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=gold HATCHLIGHT_LINKER_GOLD)
if(HATCHLIGHT_LINKER_GOLD)
  add_link_options(-fuse-ld=gold)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HatchlightDependencies)
include(EmbedShaders)
include(HatchlightLayers)

option(HATCHLIGHT_BUILD_TESTS "Build the test suite" ON)
option(HATCHLIGHT_SANITIZED_TEST_SUBSET
       "Build of the GL render tests only those the sanitizer run repeats (label asan-render)" OFF)

add_subdirectory(render)
add_subdirectory(firmware-host)
# The modules the programs dlopen are built with them: deploy/make-debs.sh and the tests build
# the programs by name. The renderer loads the image codecs and, for a mixed-reality plate from
# a file, the file camera plugin; the daemon the file camera plugin.
foreach(module hatchlight-image-codecs hatchlight-camera-file)
  if(TARGET ${module})
    add_dependencies(hatchlight ${module})
  endif()
endforeach()
if(TARGET hatchlight-camera-file)
  add_dependencies(hatchlight-inputd hatchlight-camera-file)
endif()

if(HATCHLIGHT_BUILD_TESTS)
  enable_testing()
  include(HatchlightTesting)
  add_subdirectory(tests)
endif()

include(Packaging)
hatchlight_print_feature_summary()
