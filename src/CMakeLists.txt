add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(edges)
add_subdirectory(edit)
add_subdirectory(seam)
add_subdirectory(calib)
add_subdirectory(poses)
add_subdirectory(capture)
# The build's identity for --version: the capture folder has decided which optional
# backends are built (SEAMLINE_FEATURE_*), the install layout where the data goes.
file(RELATIVE_PATH SEAMLINE_BIN_TO_DATA "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/seamline")
configure_file(core/seamline_build_config.h.in "${PROJECT_BINARY_DIR}/generated/seamline_build_config.h" @ONLY)
add_subdirectory(cli)
add_subdirectory(app)
