# One fuzz target per parser (fuzz/README.md). With OMPL_HNT_LIBFUZZER (clang) each links libFuzzer and
# scripts/fuzz runs it; otherwise each links RunInputs.cpp and ctest replays its seeds and kept crash inputs.
set(OMPL_HNT_FUZZ_SHARED ${PROJECT_SOURCE_DIR}/../shared/data)
set(OMPL_HNT_FUZZ_TARGETS "")

# ompl_hnt_fuzz_target(Name [shared data files used as extra seeds])
function(ompl_hnt_fuzz_target name)
  set(target ompl_hnt_fuzz_${name})
  if(OMPL_HNT_LIBFUZZER)
    add_executable(${target} ${name}Fuzzer.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${name}Fuzzer.cpp RunInputs.cpp)
  endif()
  target_compile_options(${target} PRIVATE ${OMPL_HNT_WARNINGS})
  target_compile_definitions(${target} PRIVATE OMPL_HNT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/data/robots"
                                               OMPL_HNT_FUZZ_SCENE="gen:rooms2d?rows=1&cols=2&seed=1")
  target_link_libraries(${target} PRIVATE ompl_hnt)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  foreach(file ${ARGN})
    if(EXISTS ${file})
      list(APPEND inputs ${file})
    endif()
  endforeach()
  # scripts/fuzz reads the seed list from here.
  string(REPLACE ";" "\n" lines "${inputs}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.inputs "${lines}\n")
  if(NOT OMPL_HNT_LIBFUZZER)
    add_test(NAME fuzz_inputs_${name} COMMAND ${target} ${inputs})
    set_tests_properties(fuzz_inputs_${name} PROPERTIES LABELS fuzz)
  endif()
  set(OMPL_HNT_FUZZ_TARGETS ${OMPL_HNT_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

set(maps ${OMPL_HNT_FUZZ_SHARED}/movingai_hog2/mapf)
ompl_hnt_fuzz_target(MovingAIMap ${PROJECT_SOURCE_DIR}/tests/data/split.map ${PROJECT_SOURCE_DIR}/tests/data/bad_width.map
                     ${maps}/room-32-32-4.map ${maps}/maze-32-32-2.map)
ompl_hnt_fuzz_target(SceneFile ${PROJECT_SOURCE_DIR}/tests/data/empty10.json ${PROJECT_SOURCE_DIR}/tests/data/solid.json
                     ${PROJECT_SOURCE_DIR}/tests/data/malformed.json)
ompl_hnt_fuzz_target(Generator)
set(mbm ${OMPL_HNT_FUZZ_SHARED}/motion_bench_maker/configs/scenes)
ompl_hnt_fuzz_target(PlanningScene ${PROJECT_SOURCE_DIR}/data/robots/planar3_scene.yaml ${mbm}/box/scene_box.yaml
                     ${mbm}/bookshelf/scene_small.yaml ${mbm}/cage/scene_cage.yaml)
ompl_hnt_fuzz_target(MotionPlanRequest ${PROJECT_SOURCE_DIR}/data/robots/planar3_request.yaml)
set(vamp ${OMPL_HNT_FUZZ_SHARED}/vamp_mbm)
ompl_hnt_fuzz_target(Urdf ${PROJECT_SOURCE_DIR}/data/robots/planar3.urdf ${vamp}/ur5/ur5_spherized.urdf
                     ${vamp}/panda/panda_spherized.urdf)
ompl_hnt_fuzz_target(Srdf ${PROJECT_SOURCE_DIR}/data/robots/ur5_spherized.srdf ${vamp}/panda/panda.srdf)
ompl_hnt_fuzz_target(ModelFile)
ompl_hnt_fuzz_target(RoadmapFile ${PROJECT_SOURCE_DIR}/tests/data/roadmap_format1.hntr)
ompl_hnt_fuzz_target(PairDataset)
string(REPLACE ";" " " targets "${OMPL_HNT_FUZZ_TARGETS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets "${targets}\n")
