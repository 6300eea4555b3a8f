# The input daemon. Each folder is one library; device backends compile only when their
# library was found, the pure logic always.
add_subdirectory(gpio)
add_subdirectory(hid)
add_subdirectory(evdev)
add_subdirectory(hotplug)
add_subdirectory(sim)
add_subdirectory(mapping)
add_subdirectory(osc)
if(HATCHLIGHT_HAVE_CAMERA)
  add_subdirectory(camera)
endif()
add_subdirectory(inputd)
