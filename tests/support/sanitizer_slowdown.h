#pragma once
// How many times slower the code of this test binary runs than in the release build: 1 there,
// about 6 under AddressSanitizer (the CI's second suite; measured on test_run_panel: 12 s
// release, 85 s sanitized). Tests that make a run long on purpose, to watch it grow and stop
// it while it runs, divide that run's work by it, so that both suites watch for the same few
// seconds: the sanitizers check the same code on fewer steps.
namespace paynter::test {

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PAYNTER_TEST_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(PAYNTER_TEST_UNDER_ASAN)
inline constexpr double kSanitizerSlowdown = 6.0;
#else
inline constexpr double kSanitizerSlowdown = 1.0;
#endif

} // namespace paynter::test
