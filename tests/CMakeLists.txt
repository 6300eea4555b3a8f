add_subdirectory(unit)
add_subdirectory(input)
add_subdirectory(render)
add_subdirectory(e2e)
