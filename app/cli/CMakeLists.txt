file(GLOB PAYNTER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(paynter-cli ${PAYNTER_CLI_SOURCES})
# Widgets only for `run --plot`; without it main() creates a QCoreApplication.
target_link_libraries(paynter-cli PRIVATE Paynter::Core Paynter::Widgets paynter_common)
target_compile_definitions(paynter-cli PRIVATE PAYNTER_VERSION="${PROJECT_VERSION}")
