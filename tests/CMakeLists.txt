# Test executables, one folder per area. Labels: unit, integration, gui.
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(perception)
