// Timing assertions only mean something in an optimised build without sanitizers.
#pragma once

#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__)
#define ACTIVA_SKIP_UNLESS_TIMING_BUILD() GTEST_SKIP() << "timing needs an optimised build without sanitizers"
#else
#define ACTIVA_SKIP_UNLESS_TIMING_BUILD() (void)0
#endif
