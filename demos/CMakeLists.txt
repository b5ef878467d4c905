# Each demo is built and run by ctest as a smoke test.
foreach(demo fmm_simple_setup simple_setup benchmark informed_heuristic sphere_sampler arm_trajectory
        mobile_manipulator)
  add_executable(${demo} ${demo}.cpp)
  target_compile_options(${demo} PRIVATE ${OMPL_HNT_WARNINGS})
  target_link_libraries(${demo} PRIVATE ompl_hnt)
  if(OMPL_HNT_BUILD_TESTS)
    add_test(NAME demo_${demo} COMMAND ${demo})
  endif()
endforeach()

target_compile_definitions(arm_trajectory PRIVATE OMPL_HNT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/data/robots")
target_compile_definitions(mobile_manipulator PRIVATE OMPL_HNT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                           OMPL_HNT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/data/robots")

if(OMPL_HNT_BUILD_TESTS)
  set_tests_properties(demo_benchmark PROPERTIES FIXTURES_SETUP benchmark_log)
  set_tests_properties(demo_arm_trajectory demo_informed_heuristic demo_mobile_manipulator PROPERTIES LABELS slow)
  # Its training takes both cores for a minute and more: alone, so that the timed demos beside it (AIT* with
  # one second to solve) keep theirs.
  set_tests_properties(demo_mobile_manipulator PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  # OMPL's own tool (Debian's ompl-demos) must read the log the benchmark demo wrote.
  find_program(OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
  if(OMPL_BENCHMARK_STATISTICS)
    add_test(NAME demo_benchmark_statistics
             COMMAND sh -c "rm -f hntfields.db && \"$0\" hntfields.log -d hntfields.db && test -s hntfields.db"
                     ${OMPL_BENCHMARK_STATISTICS})
    set_tests_properties(demo_benchmark_statistics PROPERTIES FIXTURES_REQUIRED benchmark_log)
  endif()
endif()

# The Python demo (a notebook as a script): trains, draws T's contours and a batch of paths into a PNG.
if(OMPL_HNT_BUILD_PYTHON AND OMPL_HNT_BUILD_TESTS)
  add_test(NAME demo_notebook COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/notebook.py
                                      --out ${CMAKE_CURRENT_BINARY_DIR}/notebook.png)
  set_tests_properties(demo_notebook PROPERTIES LABELS python ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
