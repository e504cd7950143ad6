# The workbench: a library (everything the tests drive) and a thin executable.
find_package(Qt5 REQUIRED COMPONENTS Widgets)
find_package(VTK REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingAnnotation RenderingFreeType
             InteractionStyle InteractionWidgets FiltersCore FiltersSources)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTOUIC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui)

add_library(seamline_app STATIC
  sanitizer_gl.cpp
  app_options.cpp
  autosave.cpp
  capture_feed.cpp
  source_opener.cpp
  torch_check.cpp
  input_guards.cpp
  jobs/calibration_jobs.cpp
  jobs/colour_seam_jobs.cpp
  jobs/detection_jobs.cpp
  jobs/rerun_memory.cpp
  jobs/document_jobs.cpp
  jobs/hand_eye_jobs.cpp
  jobs/job_gate.cpp
  jobs/notices.h
  line_edits.cpp
  path_edits.cpp
  main_window.cpp
  program_export.cpp
  part_report.cpp
  seam_paths.cpp
  session.cpp
  session_file.cpp
  weld_settings_json.cpp
  startup.cpp
  workbench.cpp
  commands/line_edit_command.cpp
  commands/path_edit_command.cpp
  commands/replace_clouds_command.cpp
  commands/replace_detection_command.cpp
  commands/set_calibration_command.cpp
  commands/set_kept_command.cpp
  commands/set_weld_settings_command.cpp
  dialogs/calibration_dialog.cpp
  dialogs/capture_dialog.cpp
  dialogs/capture_dialog_grab.cpp
  dialogs/robot_pose_grabs.cpp
  dialogs/export_dialog.cpp
  dialogs/hand_eye_dialog.cpp
  dialogs/help_dialogs.cpp
  dialogs/path_export_dialog.cpp
  dialogs/program_export_dialog.cpp
  panels/inspector_panel.cpp
  panels/joint_text.cpp
  panels/lines_model.cpp
  panels/lines_panel.cpp
  panels/log_panel.cpp
  panels/param_editor.cpp
  panels/path_box.cpp
  panels/colour_panel.cpp
  panels/passthrough_panel.cpp
  panels/poses_panel.cpp
  panels/torch_box.cpp
  panels/range_slider.cpp
  panels/parameters_panel.cpp
  panels/quantity_edit.cpp
  tools/calibration_tool.cpp
  tools/capture_tool.cpp
  tools/colour_seam_tool.cpp
  tools/detection_tool.cpp
  tools/document_tool.cpp
  tools/hand_eye_tool.cpp
  tools/help_tool.cpp
  tools/history_tool.cpp
  tools/jobs_tool.cpp
  tools/line_edit_tool.cpp
  tools/lines_tool.cpp
  tools/log_tool.cpp
  tools/passthrough_tool.cpp
  tools/poses_tool.cpp
  tools/report_tool.cpp
  tools/torch_tool.cpp
  tools/view_tool.cpp
  tools/workbench_tool.cpp
  view/cloud_actor.cpp
  view/torch_actor.cpp
  view/edit_handles.cpp
  view/frame_axes.cpp
  view/glyph_actors.cpp
  view/interaction_style.cpp
  view/line_drag.cpp
  view/modes/box_mode.cpp
  view/modes/drag_mode.cpp
  view/modes/point_modes.cpp
  view/modes/select_mode.cpp
  view/lines_actor.cpp
  view/passthrough_box.cpp
  view/path_actor.cpp
  view/picking.cpp
  view/point_size.cpp
  view/planes_actor.cpp
  view/scale_bar.cpp
  view/progressive_render.cpp
  view/scene_view.cpp
  view/scene_view_modes.cpp
  view/view_presets.cpp
  ${PROJECT_SOURCE_DIR}/resources/seamline.qrc
)
target_include_directories(seamline_app SYSTEM PUBLIC ${VTK_INCLUDE_DIRS})
# The forms' generated headers, for the tests that drive the window's actions.
target_include_directories(seamline_app PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/seamline_app_autogen/include)
target_link_libraries(seamline_app
  PUBLIC seamline_edit seamline_edges seamline_poses seamline_calib seamline_registration seamline_capture seamline_core Qt5::Widgets ${VTK_LIBRARIES}
  PRIVATE seamline_warnings nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS seamline_app MODULES ${VTK_LIBRARIES})
# Help > User guide from a build folder: the source tree's guide (an installed
# program uses the installed one, dialogs/help_dialogs.cpp).
set_source_files_properties(dialogs/help_dialogs.cpp PROPERTIES
  COMPILE_DEFINITIONS "SEAMLINE_SOURCE_DOCS=\"${PROJECT_SOURCE_DIR}/docs\"")
# Where Debian's Mesa keeps its DRI drivers (sanitizer builds keep one loaded: sanitizer_gl.h).
set_source_files_properties(sanitizer_gl.cpp PROPERTIES
  COMPILE_DEFINITIONS "SEAMLINE_MESA_DRI_DIR=\"/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri\"")
target_link_libraries(seamline_app PRIVATE ${CMAKE_DL_LIBS})

add_executable(seamline main.cpp)
target_link_libraries(seamline PRIVATE seamline_app seamline_warnings)
