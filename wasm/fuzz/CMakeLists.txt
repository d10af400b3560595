# The fuzz targets (docs/fuzzing.md): one executable per target, linked with libFuzzer's main. The
# whole build (core, engine, tests, targets) is compiled by scripts/sanitize.sh with clang,
# AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage, so these targets see the
# same sanitized library that the sanitized test binary runs.
foreach(target number_reader grade api)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../bindings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_number_reader PRIVATE rotexercise)
target_link_libraries(fuzz_grade PRIVATE rotexercise)
# The checked API as JS sees it: the glue of the bindings is plain C++ (no emscripten in it).
target_sources(fuzz_api PRIVATE ../bindings/glue.cpp)
target_link_libraries(fuzz_api PRIVATE rotcore)
