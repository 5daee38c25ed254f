// libFuzzer entry point; the harness (what is checked) is in harness_expression.h, shared with
// the regression test tests/core/reliability/test_fuzz_regressions.cpp.
#include "fuzz/harness_expression.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    paynter::fuzz::fuzzExpression(data, size);
    return 0;
}
