# Sourced by tools/test.sh and tools/fuzz.sh: how the sanitizer builds are configured.
# At -O1 with line tables only (-g1): enough for file:line in every report, and on a 2-core
# machine half the compile time of -O2 -g (valijson's schema_check.cpp: 62 s vs 123 s).
sanitizer_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DACTIVA_BUILD_BENCH=OFF)
# The AddressSanitizer + UBSan build is clang's, with libFuzzer's coverage in every library, so
# that one build holds both the tests and the fuzz targets (one compile of the tree fewer).
asan_fuzz_flags=("${sanitizer_flags[@]}" -DCMAKE_CXX_COMPILER=clang++ -DACTIVA_SANITIZE=ON -DACTIVA_FUZZ=ON)
