# The fuzz targets (docs/fuzzing.md), in the sanitized clang builds only.
# - fuzz_<target>: one libFuzzer executable per target, for `npm run fuzz` (scripts/fuzz.sh builds them in
#   build/fuzz, whose whole tree has libFuzzer's coverage, -fsanitize=fuzzer-no-link).
# - fuzz_replay: the three targets in one plain executable that replays their corpora, for CI
#   (scripts/sanitize.sh builds it in build/sanitize, next to the sanitized test binary, without coverage).
set(FUZZ_TARGETS number_reader grade api)
set(fuzz_api_EXTRA ../bindings/glue.cpp)  # the checked API as JS sees it: the bindings' glue is plain C++
set(fuzz_number_reader_LIBS rotexercise)
set(fuzz_grade_LIBS rotexercise)
set(fuzz_api_LIBS rotcore)
set(fuzz_number_reader_ENTRY rotFuzzNumberReader)
set(fuzz_grade_ENTRY rotFuzzGrade)
set(fuzz_api_ENTRY rotFuzzApi)

add_executable(fuzz_replay replay_main.cpp)
foreach(target ${FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_${target}.cpp ${fuzz_${target}_EXTRA})
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../bindings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_${target}_LIBS})

  # The same source for the replay, its entry point renamed so that the three link together.
  add_library(replay_${target} OBJECT fuzz_${target}.cpp ${fuzz_${target}_EXTRA})
  target_include_directories(replay_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../bindings)
  target_compile_definitions(replay_${target} PRIVATE LLVMFuzzerTestOneInput=${fuzz_${target}_ENTRY})
  target_link_libraries(replay_${target} PRIVATE ${fuzz_${target}_LIBS})
  target_sources(fuzz_replay PRIVATE $<TARGET_OBJECTS:replay_${target}>)
  target_link_libraries(fuzz_replay PRIVATE ${fuzz_${target}_LIBS})
endforeach()
