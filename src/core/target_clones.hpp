#pragma once
// Internal: ARENA_TARGET_CLONES before a hot function compiles it for x86-64-v4 (AVX-512: 32 vector registers),
// x86-64-v3 (AVX2, FMA) and the baseline, and the loader picks the clone the CPU runs (GCC's target_clones).
// Empty elsewhere and in the AddressSanitizer build, which then tests the baseline clone, the plain version.
// The clones stay because the plan is several times slower with the baseline alone: bench/bench_plan
// (examples/powerline.yaml, --threads 1) run under taskset -c 1 on the two builds in turn. Where a file is not
// compiled with -ffp-contract=off (CMakeLists.txt), the v3 and v4 clones may fuse a * b + c, so their last bits,
// and the fronts, can differ from the baseline's.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define ARENA_TARGET_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define ARENA_TARGET_CLONES
#endif
