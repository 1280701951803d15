# leggen_ui_charts: the charts (Qt Charts), shared by the workbench and by `leggen-cli report`,
# which draws them without a display (QT_QPA_PLATFORM=offscreen).
add_library(leggen_ui_charts STATIC
  charts/box_plot_chart.cpp
  charts/chart_export.cpp
  charts/chart_style.cpp
  charts/design_chart.cpp
  charts/fitness_chart.cpp
  charts/front_chart.cpp
  charts/hypervolume_chart.cpp
  charts/reference_chart.cpp
  charts/robustness_chart.cpp
  charts/scatter_chart.cpp)
add_library(leggen::ui_charts ALIAS leggen_ui_charts)
target_include_directories(leggen_ui_charts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(leggen_ui_charts PUBLIC leggen::core Qt6::Widgets Qt6::Charts Qt6::Svg)
leg_set_warnings(leggen_ui_charts)

# leggen_ui_viewport: the 3D viewport (OpenGL 3.3 core), replay, offscreen frames and video export,
# shared by the workbench and by `leggen-cli replay --video`.
add_library(leggen_ui_viewport STATIC
  viewport/camera.cpp
  viewport/design_ghosts.cpp
  viewport/elided_label.cpp
  viewport/flow_layout.cpp
  viewport/offscreen_renderer.cpp
  viewport/readout.cpp
  viewport/replay_bar.cpp
  viewport/replay_player.cpp
  viewport/scene_renderer.cpp
  viewport/video_export.cpp
  viewport/viewport_panel.cpp
  viewport/viewport_widget.cpp)
add_library(leggen::ui_viewport ALIAS leggen_ui_viewport)
target_include_directories(leggen_ui_viewport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(leggen_ui_viewport PUBLIC leggen::core Qt6::Widgets Qt6::Gui Qt6::OpenGL
                                                Qt6::OpenGLWidgets Qt6::Concurrent)
leg_set_warnings(leggen_ui_viewport)

# leggen_ui: the workbench (main window, panels, robot document, evolution controller + worker
# thread). The compiled-in resources (presets, icon) come from resources/leggen.qrc.
qt_add_resources(LEG_UI_RESOURCES ${PROJECT_SOURCE_DIR}/resources/leggen.qrc)
add_library(leggen_ui STATIC
  workbench/active_clock.cpp
  workbench/batch_dialog.cpp
  workbench/charts_panel.cpp
  workbench/command_line.cpp
  workbench/design_ranges.cpp
  workbench/dock_layout.cpp
  workbench/documentation.cpp
  workbench/evolution_controller.cpp
  workbench/evolution_panel.cpp
  workbench/evolution_worker.cpp
  workbench/figure_view.cpp
  workbench/file_kind.cpp
  workbench/folder_follower.cpp
  workbench/folder_trash.cpp
  workbench/form_panel.cpp
  workbench/legend_strip.cpp
  workbench/genome_replay.cpp
  workbench/main_window.cpp
  workbench/main_window_actions.cpp
  workbench/main_window_replay.cpp
  workbench/main_window_runs.cpp
  workbench/published_batch.cpp
  workbench/recent_files.cpp
  workbench/robot_document.cpp
  workbench/robot_panel.cpp
  workbench/robot_presets.cpp
  workbench/robustness_panel.cpp
  workbench/robustness_worker.cpp
  workbench/run_status_bar.cpp
  workbench/runs_panel.cpp
  workbench/shortcuts_dialog.cpp
  workbench/video_dialog.cpp
  workbench/walk_cost_probe.cpp
  workbench/world_presets.cpp
  ${LEG_UI_RESOURCES})
add_library(leggen::ui ALIAS leggen_ui)
target_include_directories(leggen_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(leggen_ui PUBLIC leggen::ui_charts leggen::ui_viewport Qt6::Widgets)
leg_set_warnings(leggen_ui)
