add_subdirectory(control)
add_subdirectory(frame)
add_subdirectory(npr)
add_subdirectory(scene)
