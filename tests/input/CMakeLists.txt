add_subdirectory(gpio)
add_subdirectory(hid)
add_subdirectory(sim)
add_subdirectory(mapping)
