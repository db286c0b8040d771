# passo_ui: Qt Widgets, Qt Charts, Qt PDF (the report's preview) and VTK over the core, io and device layers.
# List VTK components: a bare find_package(VTK) asks for Debian's Qt 5 modules (platform-notes.md).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor FiltersSources FiltersCore RenderingCore RenderingOpenGL2
  RenderingUI InteractionStyle RenderingFreeType RenderingAnnotation IOImage)

add_subdirectory(report)

set(PASSO_UI_SOURCES
  axis_ticks.cpp axis_ticks.h
  app_settings.cpp app_settings.h
  audit_log_view.cpp audit_log_view.h
  calibration_page.cpp calibration_page.h
  calibration_wizard.cpp calibration_wizard.h
  device_stream.cpp device_stream.h
  gait_cycle_chart.cpp gait_cycle_chart.h
  chart_text_fit.cpp chart_text_fit.h
  flow_layout.cpp flow_layout.h
  gait_phase_chart.cpp gait_phase_chart.h
  csv_mapping_dialog.cpp csv_mapping_dialog.h
  main_window.cpp main_window.h
  path_view.cpp path_view.h
  patient_page.cpp patient_page.h
  live_chart.cpp live_chart.h
  recording_page.cpp recording_page.h
  report_page.cpp report_page.h
  recording_pair.cpp recording_pair.h
  review_page.cpp review_page.h
  review_session.cpp review_session.h
  signal_chart.cpp signal_chart.h
  segment_stride_table_model.cpp segment_stride_table_model.h
  stride_table_model.cpp stride_table_model.h
  stride_table_view.cpp stride_table_view.h
  stride_trend_chart.cpp stride_trend_chart.h
  time_scroll_bar.cpp time_scroll_bar.h
  visits_view.cpp visits_view.h
  vtk_view.cpp vtk_view.h
  workflow.cpp workflow.h
  workspace_location.cpp workspace_location.h
)
add_library(passo_ui STATIC ${PASSO_UI_SOURCES})
list(TRANSFORM PASSO_UI_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
set(PASSO_UI_SOURCES ${PASSO_UI_SOURCES} PARENT_SCOPE)  # for lupdate (translations/)

set_target_properties(passo_ui PROPERTIES AUTOMOC ON)
target_include_directories(passo_ui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(passo_ui PUBLIC
  passo_report passo_device passo_io passo_core
  Qt6::Widgets Qt6::Charts Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Pdf Qt6::PdfWidgets
  ${VTK_LIBRARIES} passo_options)
# Without the VTK auto-init the scene silently renders black (platform-notes.md).
vtk_module_autoinit(TARGETS passo_ui MODULES ${VTK_LIBRARIES})

# Translations: English source strings, Italian and German .ts in translations/, .qm embedded under
# :/i18n. Without SOURCES lupdate would scan only this target's files (platform-notes.md). They go into
# passo_report, below the GUI, so that `passo-cli analyze --pdf --language` prints the translated report.
qt_add_translations(passo_report
  TS_FILES "${PROJECT_SOURCE_DIR}/translations/passo_it.ts" "${PROJECT_SOURCE_DIR}/translations/passo_de.ts"
  SOURCES ${PASSO_UI_SOURCES} ${PASSO_REPORT_SOURCES}
  RESOURCE_PREFIX "/i18n")
