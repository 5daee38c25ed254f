# The core library: model, causality, equations, solvers, analyses, file format.
# It links QtCore, Eigen and SUNDIALS, never a GUI module. CVODES (forward sensitivities) is a
# superset of CVODE exporting the same symbols, so it replaces CVODE: linking both would bind
# each CVode* call to whichever library the loader finds first. ARKODE (core/solve/arkode_solver)
# exports ARKStep* names of its own.
file(GLOB_RECURSE PAYNTER_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(paynter_core STATIC ${PAYNTER_CORE_SOURCES})
add_library(Paynter::Core ALIAS paynter_core)
target_include_directories(paynter_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(paynter_core
  PUBLIC Qt6::Core Eigen3::Eigen paynter_common
  PRIVATE SUNDIALS::cvodes_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
          yaml-cpp  # BondGraphTools .bg import (io/bgt_file), Debian's libyaml-cpp-dev
          PkgConfig::LIBZIP) # FMU export (fmi/fmu_export), Debian's libzip-dev
# The Qt, Eigen and standard headers most files include, parsed once: they were 4 of the 9 s a
# typical file takes to compile (tape.h brings Eigen everywhere), and CI builds the core twice.
target_precompile_headers(paynter_core PRIVATE
  <QString> <QStringList> <QJsonObject> <QJsonArray> <QJsonValue> <QMap> <QHash>
  <Eigen/Dense> <algorithm> <cmath> <functional> <map> <memory> <optional> <vector>)
# Where core/io/install_paths.cpp finds the shipped data: relative to the installed program
# (GNUInstallDirs' bin -> share/paynter), or in the source tree when run from the build tree.
file(RELATIVE_PATH PAYNTER_BIN_TO_DATA "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/paynter")
set_source_files_properties(io/install_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "PAYNTER_BIN_TO_DATA=\"${PAYNTER_BIN_TO_DATA}\";PAYNTER_SOURCE_LIBRARY_DIR=\"${PROJECT_SOURCE_DIR}/resources/library\";PAYNTER_SOURCE_PROJECTS_DIR=\"${PROJECT_SOURCE_DIR}/projects\"")
if(PAYNTER_UNITY)
  set_target_properties(paynter_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
