# Fuzz targets of the readers (fuzz_targets.hpp). surge_fuzz, a seeded mutation driver,
# builds with any compiler and runs briefly in the default suite (label fuzz); with clang
# and -DSURGE_FUZZ=ON, one libFuzzer executable per target (surge_libfuzz_TARGET) for
# long runs (docs/running.md#fuzzing).
add_library(surge_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(surge_fuzz_targets PUBLIC surge_gencase surge_solver surge_post)
target_compile_definitions(surge_fuzz_targets PRIVATE SURGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(surge_fuzz fuzz_driver.cpp)
target_link_libraries(surge_fuzz PRIVATE surge_fuzz_targets)
# The *_sealed targets are left out of the suite: they reach HDF5 1.10's own crashes and
# hangs on malformed metadata within seconds (docs/decisions.md), which the checksum keeps
# away from every file that Surge did not write.
foreach(target xml case_h5 part_h5 checkpoint_h5)
  add_test(NAME fuzz.${target}
           COMMAND surge_fuzz ${target} --seconds 15 --seed 17 --artifacts ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()

if(SURGE_FUZZ)
  foreach(target xml case_h5 part_h5 checkpoint_h5 case_h5_sealed part_h5_sealed checkpoint_h5_sealed)
    add_executable(surge_libfuzz_${target} fuzz_libfuzzer.cpp)
    target_compile_definitions(surge_libfuzz_${target} PRIVATE SURGE_FUZZ_TARGET="${target}")
    target_compile_options(surge_libfuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(surge_libfuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(surge_libfuzz_${target} PRIVATE surge_fuzz_targets)
  endforeach()
endif()
