find_package(GTest REQUIRED)
include(GoogleTest)

# One gtest executable per library folder (tests mirror the libraries), plus the
# end-to-end validation runs, which carry the ctest label `validation`.
function(surge_test_folder folder libs label)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  set(exe surge_${folder}_tests)
  file(GLOB support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
  add_executable(${exe} ${srcs} ${support})
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${exe} PRIVATE ${libs} GTest::gtest_main VTK::CommonCore
                        VTK::CommonDataModel VTK::IOXML)
  target_compile_definitions(${exe} PRIVATE
    SURGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SURGE_EXE="$<TARGET_FILE:surge>")
  add_dependencies(${exe} surge)
  if(label)
    gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${label})
  else()
    gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 120)
  endif()
endfunction()

surge_test_folder(core "surge_core;surge_solver" "")
surge_test_folder(gencase "surge_gencase" "")
surge_test_folder(solver "surge_solver" "")
surge_test_folder(post "surge_post" "")
surge_test_folder(campaign "surge_campaign" "")
# `surge campaign --engine slurm` on a single-node Slurm of localhost (needs slurm-wlm, munge).
add_test(NAME campaign.slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign/slurm_test.sh $<TARGET_FILE:surge>)
set_tests_properties(campaign.slurm PROPERTIES LABELS slurm TIMEOUT 300 RUN_SERIAL TRUE)
surge_test_folder(validation "surge_gencase;surge_solver;surge_post" "validation")
add_subdirectory(scripts)  # post-processing scripts (scripts/plot_*.py, render_particles)
add_subdirectory(fuzz)     # fuzz targets of the readers: a short run per target (label fuzz)
add_subdirectory(docs)     # links and repository paths named in README.md and docs/*.md
