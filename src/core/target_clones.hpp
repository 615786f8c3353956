#pragma once
// Internal: ARENA_TARGET_CLONES before a hot function compiles it for x86-64-v4 (AVX-512: 32 vector registers),
// x86-64-v3 (AVX2, FMA) and the baseline, and the loader picks the clone the CPU runs (GCC's target_clones).
// Empty elsewhere and in the AddressSanitizer build (which then tests the baseline version alone).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define ARENA_TARGET_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define ARENA_TARGET_CLONES
#endif
