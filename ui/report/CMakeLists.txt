# passo_report: the PDF report, painted with QtGui only (no Widgets), so that `passo-cli analyze --pdf`
# prints the same report as the GUI from the command line.
set(PASSO_REPORT_SOURCES
  event_colours.h
  report_labels.cpp report_labels.h
  report_pdf.cpp report_pdf.h
  report_segment_pdf.cpp report_segment_pdf.h
  report_painter.cpp report_painter.h
  report_plot.cpp report_plot.h
  translations.cpp translations.h
  core_text.cpp core_text.h
)
add_library(passo_report STATIC ${PASSO_REPORT_SOURCES})
list(TRANSFORM PASSO_REPORT_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
set(PASSO_REPORT_SOURCES ${PASSO_REPORT_SOURCES} PARENT_SCOPE)
target_include_directories(passo_report PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(passo_report PUBLIC passo_core passo_io Qt6::Gui passo_options)
