# Installs the build tree into a scratch prefix, runs the installed ompl-hnt, then configures, builds and runs a
# consumer project against the prefix twice: with the compiler's default flags, and under AddressSanitizer.
file(REMOVE_RECURSE ${WORK_DIR})

function(run_or_fail what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${what} failed (${rc})")
  endif()
endfunction()

run_or_fail("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
# No LD_LIBRARY_PATH: the installed program must find its library by itself.
run_or_fail("the installed ompl-hnt" ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH
            ${WORK_DIR}/prefix/bin/ompl-hnt info "gen:rooms2d?rows=2&cols=2&seed=1" --json)

# Eigen switches to its own aligned allocator under AddressSanitizer; EIGEN_MALLOC_ALREADY_ALIGNED=1 keeps the
# allocator every library built without sanitizers uses (glibc's malloc is 16-byte aligned on x86-64).
set(asan_flags "-fsanitize=address -fno-omit-frame-pointer -DEIGEN_MALLOC_ALREADY_ALIGNED=1")
foreach(variant default asan)
  set(flags "")
  set(type Release)
  if(variant STREQUAL "asan")
    set(flags "-DCMAKE_CXX_FLAGS=${asan_flags}")
    set(type RelWithDebInfo)
  endif()
  run_or_fail("configure of the ${variant} consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/${variant}
              -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=${type} ${flags})
  run_or_fail("build of the ${variant} consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/${variant})
  file(MAKE_DIRECTORY ${WORK_DIR}/${variant}/run)
  run_or_fail("the ${variant} consumer" ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
              ${WORK_DIR}/${variant}/consumer ${WORK_DIR}/${variant}/run)
endforeach()
