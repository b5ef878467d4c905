# The Python module ompl_hnt: the library bound with pybind11 into one extension module. It is built into
# build/python (PYTHONPATH=build/python uses it from the build tree) and installed into OMPL_HNT_PYTHON_DIR
# under the prefix, its type stubs (ompl_hnt.pyi) beside it.
pybind11_add_module(ompl_hnt_python MODULE NO_EXTRAS
  src/Module.cpp src/Arrays.cpp src/Errors.cpp src/SceneBindings.cpp src/ModelBindings.cpp
  src/TrainBindings.cpp src/PlanBindings.cpp src/GroundTruthBindings.cpp)
set(OMPL_HNT_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)
set_target_properties(ompl_hnt_python PROPERTIES OUTPUT_NAME ompl_hnt
                                                 LIBRARY_OUTPUT_DIRECTORY ${OMPL_HNT_PYTHON_BUILD_DIR})
target_compile_options(ompl_hnt_python PRIVATE ${OMPL_HNT_WARNINGS})
target_link_libraries(ompl_hnt_python PRIVATE ompl_hnt_frontend)
configure_file(ompl_hnt.pyi ${OMPL_HNT_PYTHON_BUILD_DIR}/ompl_hnt.pyi COPYONLY)

# The prefix's site-packages (Python's posix_prefix scheme): on sys.path for the prefix ~/.local (the user's
# site), by PYTHONPATH elsewhere (Debian's python3 reads /usr/local/lib/python3.X/dist-packages instead).
set(OMPL_HNT_PYTHON_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "Where under the prefix the Python module is installed")
# The installed module finds the installed library: from PREFIX/OMPL_HNT_PYTHON_DIR to PREFIX/lib.
file(RELATIVE_PATH OMPL_HNT_PYTHON_TO_LIB ${CMAKE_INSTALL_PREFIX}/${OMPL_HNT_PYTHON_DIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(ompl_hnt_python PROPERTIES INSTALL_RPATH "$ORIGIN/${OMPL_HNT_PYTHON_TO_LIB}")
install(TARGETS ompl_hnt_python LIBRARY DESTINATION ${OMPL_HNT_PYTHON_DIR})
install(FILES ompl_hnt.pyi DESTINATION ${OMPL_HNT_PYTHON_DIR})

# pytest, one test per file (they run side by side), from the source tree with the build tree's module.
if(OMPL_HNT_BUILD_TESTS)
  foreach(name scene model train plan ground_truth bad_input readme)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${name} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${OMPL_HNT_PYTHON_BUILD_DIR};OMPL_HNT_CLI=$<TARGET_FILE:ompl-hnt>;OMPL_HNT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  set(prefix ${PROJECT_BINARY_DIR}/tests/python_install)
  add_test(NAME python_installed_module COMMAND sh -c
    "rm -rf \"$0\" && \"$1\" --install \"$2\" --prefix \"$0\" >/dev/null && \
     env -u LD_LIBRARY_PATH PYTHONPATH=\"$0/$3\" \"$4\" \"$5\" \"$0\""
    ${prefix} ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${OMPL_HNT_PYTHON_DIR} ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/tests/installed_module.py)
  set_tests_properties(python_installed_module PROPERTIES LABELS python)
endif()
