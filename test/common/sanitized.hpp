// Is this test binary built with AddressSanitizer? Long property tests run fewer cases there
// (the same seeds), so the sanitizer preset stays within CI's time.
#pragma once

namespace sinew_test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace sinew_test
