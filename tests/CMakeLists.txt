# Every tests/**/test_*.cpp is one Qt Test executable and one ctest case; the test tree
# mirrors the source tree. Tests run offscreen and with a fixed C locale.
file(GLOB_RECURSE PAYNTER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)

# The headers every core test includes, parsed once and reused by the tests whose compile
# options match (not the widget tests, which see the Qt Widgets definitions, nor tests with
# definitions of their own): compiling the tests was a third of each CI build.
add_library(paynter_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/precompiled.cpp)
target_link_libraries(paynter_test_pch PRIVATE Paynter::Core Qt6::Test paynter_common)
target_include_directories(paynter_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(paynter_test_pch PRIVATE
  PAYNTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PAYNTER_CLI_PATH="$<TARGET_FILE:paynter-cli>")
target_precompile_headers(paynter_test_pch PRIVATE
  <QTest> <QString> <QStringList> <QJsonObject> <QJsonArray> <QJsonDocument> <QMap>
  <Eigen/Dense> <algorithm> <cmath> <functional> <map> <memory> <optional> <vector>
  [["core/experiment/transient.h"]] [["core/io/project_file.h"]])

# The same for the widget tests: Qt Widgets, Qt Test's widget events and QCustomPlot.
add_library(paynter_widget_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/precompiled.cpp)
target_link_libraries(paynter_widget_test_pch PRIVATE Paynter::Core Paynter::Widgets Qt6::Test paynter_common)
target_include_directories(paynter_widget_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(paynter_widget_test_pch PRIVATE
  PAYNTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PAYNTER_CLI_PATH="$<TARGET_FILE:paynter-cli>")
target_precompile_headers(paynter_widget_test_pch PRIVATE
  <QTest> <QSignalSpy> <QTemporaryDir> <QApplication> <QAction> <QLineEdit> <QToolButton> <QMenu>
  <QGraphicsView> <QTableView> <QMainWindow> <QUndoStack> <QJsonObject> <QJsonArray> <Eigen/Dense>
  <cmath> <functional> <map> <memory> <optional> <vector>
  [["core/experiment/transient.h"]] [["core/io/project_file.h"]] [["widgets/plots/qcustomplot_include.h"]]
  [["widgets/editor/editor_window.h"]])

foreach(test_source ${PAYNTER_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source} ${CMAKE_CURRENT_SOURCE_DIR}/support/testsupport.h)
  target_link_libraries(${test_name} PRIVATE Paynter::Core Qt6::Test paynter_common)
  if(test_source MATCHES "/tests/widgets/") # drawing tests (QTEST_MAIN, offscreen)
    target_link_libraries(${test_name} PRIVATE Paynter::Widgets)
    target_precompile_headers(${test_name} REUSE_FROM paynter_widget_test_pch)
  elseif(NOT test_name MATCHES "^(test_kill_during_save|test_state_jacobian)$")
    target_precompile_headers(${test_name} REUSE_FROM paynter_test_pch)
  endif()
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${test_name} PRIVATE
    PAYNTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PAYNTER_CLI_PATH="$<TARGET_FILE:paynter-cli>")
  add_dependencies(${test_name} paynter-cli)
  # Each test includes its own moc file, so AUTOMOC's mocs_compilation.cpp is empty: without the
  # precompiled header it compiles in no time (with it, a second each, 80 s of a build).
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${test_name}_autogen/mocs_compilation.cpp
    TARGET_DIRECTORY ${test_name} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  add_test(NAME ${test_name} COMMAND ${test_name})
  set_tests_properties(${test_name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C" TIMEOUT 300)
endforeach()

# Helper programs that tests start as child processes (not tests themselves).
add_executable(save_child reliability/save_child.cpp reliability/large_project.h)
target_link_libraries(save_child PRIVATE Paynter::Core paynter_common)
target_include_directories(save_child PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The banded chain of the benchmarks is the test model of the exact banded Jacobian.
target_sources(test_state_jacobian PRIVATE ${PROJECT_SOURCE_DIR}/bench/chain_model.cpp)
target_include_directories(test_state_jacobian PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_kill_during_save PRIVATE PAYNTER_SAVE_CHILD_PATH="$<TARGET_FILE:save_child>")
add_dependencies(test_kill_during_save save_child)

# The FMU test host unpacks FMUs with libzip and loads their binary with dlopen.
target_link_libraries(test_fmu_host PRIVATE PkgConfig::LIBZIP ${CMAKE_DL_LIBS})
add_dependencies(test_fmu_host paynter_fmu)

# The Debian package, built by CPack and run from a scratch root (packaging/). A release
# artifact: not in the sanitizer or fuzzing trees.
find_program(PAYNTER_DPKG_DEB dpkg-deb)
if(PAYNTER_DPKG_DEB AND NOT PAYNTER_SANITIZE AND NOT PAYNTER_FUZZ)
  if(TARGET paynter)
    set(paynter_has_gui ON)
  else()
    set(paynter_has_gui OFF)
  endif()
  add_test(NAME test_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_package.sh
    ${PROJECT_BINARY_DIR} $<TARGET_FILE:paynter-cli> ${paynter_has_gui})
  set_tests_properties(test_package PROPERTIES ENVIRONMENT "LC_ALL=C" TIMEOUT 300)
endif()
