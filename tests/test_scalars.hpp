#pragma once
// The scalar types every TEMPLATE_TEST_CASE runs for: float and double. The sanitizer build
// (WHITTED_TEST_ONE_SCALAR, set by its preset) instantiates float only — its template-heavy
// tests would otherwise take most of CI's time to compile; the release build runs both.
#if defined(WHITTED_TEST_ONE_SCALAR)
#define WHITTED_TEST_SCALARS float
#else
#define WHITTED_TEST_SCALARS float, double
#endif
