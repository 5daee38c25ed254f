# The benchmarks of issue 6 (built only with -DPAYNTER_BENCH=ON; `bench/run` does that in
# its own Release build directory). Not tests: nothing here is registered with ctest.
# CVODES, not CVODE: the core links CVODES (same integrator and symbols; see core/CMakeLists.txt).
file(GLOB PAYNTER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(paynter-bench ${PAYNTER_BENCH_SOURCES})
target_link_libraries(paynter-bench PRIVATE Paynter::Core paynter_common
  SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
target_compile_definitions(paynter-bench PRIVATE
  PAYNTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PAYNTER_CLI_PATH="$<TARGET_FILE:paynter-cli>"
  PAYNTER_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  PAYNTER_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
add_dependencies(paynter-bench paynter-cli)
