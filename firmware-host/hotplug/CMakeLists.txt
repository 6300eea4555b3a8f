# Hotplug: the presence reporter and node enumeration (pure / plain filesystem) always; the
# libudev monitor only where libudev was found.
add_library(hl_hotplug STATIC presence_reporter.cpp device_nodes.cpp)
hatchlight_layer(hl_hotplug)

if(HATCHLIGHT_HAVE_UDEV)
  target_sources(hl_hotplug PRIVATE udev_monitor.cpp)
  target_link_libraries(hl_hotplug PRIVATE PkgConfig::UDEV)
  target_compile_definitions(hl_hotplug PUBLIC HATCHLIGHT_HAVE_UDEV=1)
endif()
