# The sanitizer build's cmake arguments, for scripts/check-builds.sh and
# scripts/fuzz.sh (sourced; configure with CC=clang CXX=clang++): Clang's
# ASan + UBSan, every report fatal, and the fuzz targets. Line tables are
# all the reports need: a tenth off each compile, and lighter objects to
# link, than full debug information.
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
sanitizer_build=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DESOC_FUZZ=ON -DESOC_BUILD_BENCHMARKS=OFF
  "-DCMAKE_CXX_FLAGS=$sanitize" "-DCMAKE_EXE_LINKER_FLAGS=$sanitize"
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG")
