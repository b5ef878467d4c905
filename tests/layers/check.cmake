# Proves that the build enforces the layers: a source of layer LAYER compiles against that layer's include
# root when it includes VISIBLE (a header of the layer itself or below), and fails to find HIDDEN (a header
# of a layer above).
#   cmake -DCXX=... -DROOT=<build>/layers/LAYER -DINCLUDES="a|b" -DVISIBLE=... -DHIDDEN=... -DWORK=... -P check.cmake
string(REPLACE "|" ";" includes "${INCLUDES}")
list(REMOVE_ITEM includes /usr/include)  # the compiler's own; -isystem would reorder it
set(flags -std=c++17 -fsyntax-only -I${ROOT})
foreach(dir ${includes})
  list(APPEND flags -isystem ${dir})
endforeach()
file(MAKE_DIRECTORY ${WORK})

function(compile header result output)
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${WORK}/${name}.cpp)
  file(WRITE ${source} "#include \"${header}\"\n")
  execute_process(COMMAND ${CXX} ${flags} ${source} RESULT_VARIABLE code ERROR_VARIABLE errors)
  set(${result} ${code} PARENT_SCOPE)
  set(${output} "${errors}" PARENT_SCOPE)
endfunction()

compile(${VISIBLE} code errors)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${VISIBLE} should compile under ${ROOT}:\n${errors}")
endif()
compile(${HIDDEN} code errors)
if(code EQUAL 0)
  message(FATAL_ERROR "${HIDDEN} compiled under ${ROOT}: the layer sees a layer above it")
endif()
if(NOT errors MATCHES "No such file or directory|file not found")  # GCC's and clang's words
  message(FATAL_ERROR "${HIDDEN} failed under ${ROOT} for another reason than a missing header:\n${errors}")
endif()
