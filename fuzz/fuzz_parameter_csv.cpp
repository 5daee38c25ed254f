// libFuzzer entry point; the harness (what is checked) is in harness_parameter_csv.h, shared with
// the regression test tests/core/reliability/test_fuzz_regressions.cpp.
#include "fuzz/harness_parameter_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    paynter::fuzz::fuzzParameterCsv(data, size);
    return 0;
}
