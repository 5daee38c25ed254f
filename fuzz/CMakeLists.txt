# libFuzzer targets (configure with -DPAYNTER_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++). The
# core is then compiled with coverage instrumentation and ASan + UBSan through
# paynter_common; only the targets here link libFuzzer's main. scripts/fuzz builds and runs
# them; what each checks is in its harness_*.h, which the regression test shares.
set(PAYNTER_FUZZ_TARGETS fuzz_project_reader fuzz_expression fuzz_units fuzz_parameter_table
  fuzz_parameter_csv fuzz_measured_data)
foreach(target ${PAYNTER_FUZZ_TARGETS})
  string(REPLACE "fuzz_" "harness_" harness ${target})
  add_executable(${target} ${target}.cpp ${harness}.h fuzz_support.h)
  target_link_libraries(${target} PRIVATE Paynter::Core paynter_common)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_all DEPENDS ${PAYNTER_FUZZ_TARGETS})
