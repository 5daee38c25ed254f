cmake_minimum_required(VERSION 3.25)
project(Paynter VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PAYNTER_WERROR "Treat warnings as errors (CI)" OFF)
option(PAYNTER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PAYNTER_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang++)" OFF)
option(PAYNTER_BENCH "Build the benchmarks in bench/ (bench/run turns this on in its own build)" OFF)
option(PAYNTER_GUI "Build the paynter GUI program (its window is in the widgets library and tested there)" ON)
option(PAYNTER_UNITY "Compile the libraries in batches of files (unity build): faster clean builds, as CI makes" OFF)

# One INTERFACE target carries warnings and sanitizer flags for every Paynter target.
add_library(paynter_common INTERFACE)
add_library(Paynter::Common ALIAS paynter_common)
target_compile_options(paynter_common INTERFACE -Wall -Wextra -Wpedantic)
# A switch over every value of an enum has no default: so that -Wswitch names the switch a new
# value (an element or experiment kind) must be added to. GCC has no such warning; the clang
# tree of scripts/test checks it.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(paynter_common INTERFACE -Wcovered-switch-default)
endif()
if(PAYNTER_WERROR)
  target_compile_options(paynter_common INTERFACE -Werror)
endif()
if(PAYNTER_SANITIZE)
  target_compile_options(paynter_common INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(paynter_common INTERFACE -fsanitize=address,undefined)
endif()
if(PAYNTER_FUZZ)
  # Coverage instrumentation for every target; libFuzzer's main only in fuzz/.
  target_compile_options(paynter_common INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(paynter_common INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(paynter_common INTERFACE QT_NO_KEYWORDS)

include(GNUInstallDirs) # before core/: the installed programs find their data relative to bin/
find_package(Qt6 REQUIRED COMPONENTS Core Widgets PrintSupport Svg Test)
find_package(QCustomPlotQt6 REQUIRED) # the Qt 6 build; the plain QCustomPlot package is Qt 5's
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED) # reading BondGraphTools .bg files (core/io/bgt_file)
# Writing FMUs (core/fmi/fmu_export). Through pkg-config: Debian's libzip CMake package
# also imports the zipcmp/zipmerge tools, which libzip-dev does not install.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

add_subdirectory(core)
add_subdirectory(fmu) # the FMU runtime library
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(packaging) # install rules and CPack (.deb)
if(PAYNTER_FUZZ)
  add_subdirectory(fuzz)
endif()
if(PAYNTER_BENCH)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
