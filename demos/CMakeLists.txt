# Each demo is built and run by ctest as a smoke test.
foreach(demo fmm_simple_setup)
  add_executable(${demo} ${demo}.cpp)
  target_compile_options(${demo} PRIVATE ${OMPL_HNT_WARNINGS})
  target_link_libraries(${demo} PRIVATE ompl_hnt)
  if(OMPL_HNT_BUILD_TESTS)
    add_test(NAME demo_${demo} COMMAND ${demo})
  endif()
endforeach()
