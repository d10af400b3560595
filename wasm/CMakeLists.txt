cmake_minimum_required(VERSION 3.20)
project(rotcore CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(ROT_SOURCES
  src/axis_angle.cpp
  src/batch.cpp
  src/batch_matrix.cpp
  src/checks.cpp
  src/damping.cpp
  src/dual_number.cpp
  src/dual_quaternion.cpp
  src/dual_quaternion_algebra.cpp
  src/euler.cpp
  src/interpolation.cpp
  src/keyframes.cpp
  src/matrix.cpp
  src/normalization.cpp
  src/number_reader.cpp
  src/operation_costs.cpp
  src/quaternion.cpp
  src/quaternion_readings.cpp
  src/rigid_motion.cpp
  src/rotation_space.cpp
  src/skinning.cpp
  src/skinning_checks.cpp
  # The exercises' PRNG, shared with the core's seeded samplers (rot/rotation_space.hpp).
  src/exercise/random.cpp)
# The exercise engine: its own library and its own wasm module (loaded only when an exercise opens).
# Each kind is a folder of src/exercise/kinds/ with its kind.cpp and its test specification spec.cpp.
file(GLOB EXERCISE_SOURCES CONFIGURE_DEPENDS src/exercise/*.cpp src/exercise/kinds/*/kind.cpp)
list(REMOVE_ITEM EXERCISE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/exercise/random.cpp)  # in ROT_SOURCES
file(GLOB EXERCISE_SPECS CONFIGURE_DEPENDS src/exercise/kinds/*/spec.cpp)

# The one list of kinds, made from the folders: a folder kinds/<some-kind>/ is the kind whose kind.cpp
# defines make<SomeKind>() and whose spec.cpp defines spec<SomeKind>(). The engine, kinds() and the native
# tests enumerate this list (in folder order), so adding a kind is adding its folder and nothing else.
file(GLOB KIND_FOLDERS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/exercise/kinds/*)
set(KIND_LIST "")
foreach(folder ${KIND_FOLDERS})
  if(IS_DIRECTORY ${folder})
    get_filename_component(kind ${folder} NAME)
    string(REPLACE "-" ";" words ${kind})
    set(factory "")
    foreach(word ${words})
      string(SUBSTRING ${word} 0 1 initial)
      string(TOUPPER ${initial} initial)
      string(SUBSTRING ${word} 1 -1 rest)
      string(APPEND factory "${initial}${rest}")
    endforeach()
    string(APPEND KIND_LIST "ROT_KIND(${factory})\n")
  endif()
endforeach()
set(KIND_LIST_DIR ${CMAKE_BINARY_DIR}/generated)
file(CONFIGURE OUTPUT ${KIND_LIST_DIR}/rot_kind_list.hpp
  CONTENT "// Made by wasm/CMakeLists.txt from the folders of src/exercise/kinds/: one line per kind.\n// No include guard: the includer defines ROT_KIND, includes this file, undefines it.\n${KIND_LIST}")

if(EMSCRIPTEN)
  # Never -I/usr/include inside the wasm build (it drags glibc headers in): an include folder
  # that holds only a link to GLM (TOOLCHAIN.md).
  set(GLM_LINK_DIR ${CMAKE_BINARY_DIR}/glm-include)
  file(MAKE_DIRECTORY ${GLM_LINK_DIR})
  foreach(lib glm nlohmann)
    if(NOT EXISTS ${GLM_LINK_DIR}/${lib})
      file(CREATE_LINK /usr/include/${lib} ${GLM_LINK_DIR}/${lib} SYMBOLIC)
    endif()
  endforeach()

  # Size against speed (issue 11): the module a lesson page loads is compiled for size (-Oz), except the batch
  # kernels and their bindings, an object library of their own compiled for speed (-O3): a file given -Oz and then
  # -O3 is not the same as -O3 alone with emcc 3.1.6 (measured: twice the code, 2-5x slower batches). The link stays
  # at -O3: binaryen's -Oz pass over the whole module made the batches 3-18x slower. docs/benchmarks.md measures it.
  add_library(rotcore_batch_objects OBJECT src/batch.cpp src/batch_matrix.cpp bindings/batch.cpp
    bindings/batch_raw.cpp src/skinning.cpp bindings/skinning_raw.cpp)
  target_include_directories(rotcore_batch_objects PRIVATE include bindings ${GLM_LINK_DIR})
  target_compile_options(rotcore_batch_objects PRIVATE -O3 -fwasm-exceptions -Wall -Wextra)
  set(ROT_SIZE_SOURCES ${ROT_SOURCES})
  list(REMOVE_ITEM ROT_SIZE_SOURCES src/batch.cpp src/batch_matrix.cpp src/skinning.cpp)
  add_executable(rotcore_wasm $<TARGET_OBJECTS:rotcore_batch_objects> ${ROT_SIZE_SOURCES} bindings/bindings.cpp
    bindings/glue.cpp bindings/interpolation_batch.cpp bindings/module_numbers.cpp
    bindings/rigid_motion_bindings.cpp)
  target_include_directories(rotcore_wasm PRIVATE include bindings ${GLM_LINK_DIR})
  # CMAKE_CXX_FLAGS_RELEASE's -O3 comes first on the line; this -Oz wins (the batch objects above never see it).
  target_compile_options(rotcore_wasm PRIVATE -Oz -fwasm-exceptions -Wall -Wextra)
  set(OUT_DIR ${CMAKE_SOURCE_DIR}/../web/core/gen)
  set_target_properties(rotcore_wasm PROPERTIES
    OUTPUT_NAME rotcore
    SUFFIX ".mjs"
    RUNTIME_OUTPUT_DIRECTORY ${OUT_DIR})
  target_link_options(rotcore_wasm PRIVATE
    -O3 -fwasm-exceptions --bind
    -sMODULARIZE -sEXPORT_ES6 -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH
    -sEXPORT_NAME=createRotationCore -sFILESYSTEM=0
    -sEXPORTED_FUNCTIONS=_malloc,_free
    # emmalloc: 7.7 KB less than dlmalloc (2.9 KB gzipped); the batches allocate outside their loops, measured
    # unchanged (docs/benchmarks.md)
    -sMALLOC=emmalloc
    # No eval/new Function in the glue, so the site's Content-Security-Policy needs no 'unsafe-eval' (docs/security.md).
    -sDYNAMIC_EXECUTION=0)

  # The exercise engine's module: the core's C++ (not its bindings) and the engine, JSON text in and
  # out (web/core/exercise-engine.js is its facade).
  add_executable(exercise_wasm ${ROT_SOURCES} ${EXERCISE_SOURCES} bindings/exercise_bindings.cpp)
  target_include_directories(exercise_wasm PRIVATE include ${KIND_LIST_DIR} ${GLM_LINK_DIR})
  target_compile_options(exercise_wasm PRIVATE -O3 -fwasm-exceptions -Wall -Wextra)
  set_target_properties(exercise_wasm PROPERTIES
    OUTPUT_NAME exercise-engine
    SUFFIX ".mjs"
    RUNTIME_OUTPUT_DIRECTORY ${OUT_DIR})
  target_link_options(exercise_wasm PRIVATE
    -O3 -fwasm-exceptions --bind
    -sMODULARIZE -sEXPORT_ES6 -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH
    -sEXPORT_NAME=createExerciseEngine -sFILESYSTEM=0 -sDYNAMIC_EXECUTION=0)

  # The native benchmark compiled to wasm and run by node: the batches without the JS boundary, so
  # `npm run bench` can tell the compiled code's cost from the copies' (docs/benchmarks.md).
  add_executable(rotcore_bench_wasm ${ROT_SOURCES} bench/bench_native.cpp)
  target_include_directories(rotcore_bench_wasm PRIVATE include ${GLM_LINK_DIR})
  target_compile_options(rotcore_bench_wasm PRIVATE -O3 -fwasm-exceptions)
  set_target_properties(rotcore_bench_wasm PROPERTIES SUFFIX ".cjs")
  target_link_options(rotcore_bench_wasm PRIVATE -O3 -fwasm-exceptions -sENVIRONMENT=node
    -sWASM_ASYNC_COMPILATION=0 -sALLOW_MEMORY_GROWTH -sSINGLE_FILE)
  # The skinning benchmark's "wasm inside" side (bench/skinning-bench.mjs).
  add_executable(rotcore_skinning_bench_wasm ${ROT_SOURCES} bench/skinning_bench.cpp)
  target_include_directories(rotcore_skinning_bench_wasm PRIVATE include ${GLM_LINK_DIR})
  target_compile_options(rotcore_skinning_bench_wasm PRIVATE -O3 -fwasm-exceptions)
  set_target_properties(rotcore_skinning_bench_wasm PROPERTIES SUFFIX ".cjs")
  target_link_options(rotcore_skinning_bench_wasm PRIVATE -O3 -fwasm-exceptions -sENVIRONMENT=node
    -sWASM_ASYNC_COMPILATION=0 -sALLOW_MEMORY_GROWTH -sSINGLE_FILE)
else()
  find_package(glm REQUIRED)
  find_package(GTest REQUIRED)
  enable_testing()

  add_library(rotcore STATIC ${ROT_SOURCES})
  target_include_directories(rotcore PUBLIC include)
  target_link_libraries(rotcore PUBLIC glm::glm)
  target_compile_options(rotcore PRIVATE -Wall -Wextra -Wpedantic)

  find_package(nlohmann_json REQUIRED)
  add_library(rotexercise STATIC ${EXERCISE_SOURCES})
  target_link_libraries(rotexercise PUBLIC rotcore nlohmann_json::nlohmann_json)
  target_include_directories(rotexercise PUBLIC ${KIND_LIST_DIR})
  target_compile_options(rotexercise PRIVATE -Wall -Wextra -Wpedantic)
  # CI's time (docs/fuzzing.md, "Cost in CI"): nlohmann/json is most of each kind's compile; parse it once.
  target_precompile_headers(rotexercise PRIVATE <nlohmann/json.hpp>)

  file(GLOB ROT_TESTS CONFIGURE_DEPENDS tests/*_test.cpp)
  add_executable(rotcore_tests ${ROT_TESTS} ${EXERCISE_SPECS})
  target_include_directories(rotcore_tests PRIVATE tests)
  # exercise_variants_test.cpp draws the variants of the lessons' own exercises (lessons/*/lesson.json).
  target_compile_definitions(rotcore_tests PRIVATE ROT_LESSONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../lessons")
  target_link_libraries(rotcore_tests PRIVATE rotexercise GTest::gtest_main)
  # The tests' own code at -O1 (after the build type's -O3 on the line, so it wins), its heavy headers parsed once:
  # the code under test keeps the build's flags, and the test binary compiles in about half the CPU time.
  target_compile_options(rotcore_tests PRIVATE -O1)
  target_precompile_headers(rotcore_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
  include(GoogleTest)
  gtest_discover_tests(rotcore_tests DISCOVERY_TIMEOUT 60)

  add_executable(rotcore_dump tests/dump_main.cpp)
  target_link_libraries(rotcore_dump PRIVATE rotexercise)

  add_executable(rotcore_bench bench/bench_native.cpp)
  target_link_libraries(rotcore_bench PRIVATE rotcore)
  target_compile_options(rotcore_bench PRIVATE -O3)
  add_executable(rotcore_skinning_bench bench/skinning_bench.cpp)
  target_link_libraries(rotcore_skinning_bench PRIVATE rotcore)
  target_compile_options(rotcore_skinning_bench PRIVATE -O3)

  # The libFuzzer targets, in the sanitized clang build only (scripts/sanitize.sh, docs/fuzzing.md).
  if(ROT_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()
