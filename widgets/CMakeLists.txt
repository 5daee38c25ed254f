# Drawing: renders the core's plot definitions with QCustomPlot, on screen or offscreen.
# The core never links any of this.
file(GLOB_RECURSE PAYNTER_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(paynter_widgets STATIC ${PAYNTER_WIDGETS_SOURCES})
add_library(Paynter::Widgets ALIAS paynter_widgets)
target_include_directories(paynter_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(paynter_widgets
  PUBLIC Paynter::Core Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6 paynter_common
  PRIVATE Qt6::Svg)
# Qt Widgets and QCustomPlot headers parsed once for the library's files (CI builds it twice).
target_precompile_headers(paynter_widgets PRIVATE
  <QGraphicsItem> <QGraphicsScene> <QGraphicsView> <QMainWindow> <QAbstractTableModel> <QUndoStack>
  <QPainter> <QWidget> [["widgets/plots/qcustomplot_include.h"]])
if(PAYNTER_UNITY)
  set_target_properties(paynter_widgets PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
