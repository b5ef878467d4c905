find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per layer of the library, one file per suite (or per concept of the layer).
add_executable(ompl_hnt_tests
  util/AtomicFileTest.cpp
  util/BinaryFileTest.cpp
  util/StatisticsTest.cpp
  util/UnionFindTest.cpp
  geometry/CollisionWorldTest.cpp
  robot/UrdfRobotTest.cpp
  robot/SphereModelTest.cpp
  robot/SphereRakeTest.cpp
  robot/ObstacleClearanceTest.cpp
  robot/PlanarBaseTest.cpp
  robot/FreeStepAtTest.cpp
  robot/PointRobotTest.cpp
  scene/SceneTest.cpp
  scene/SceneLoaderTest.cpp
  scene/MovingAIMapTest.cpp
  scene/SceneFileTest.cpp
  scene/SceneFileWriterTest.cpp
  scene/PlanningSceneFileTest.cpp
  scene/SdfWorldTest.cpp
  scene/GeneratorsTest.cpp
  scene/MotionCheckTest.cpp
  scene/FreeStateSamplerTest.cpp
  scene/FreeSpaceComponentsTest.cpp
  field/SpeedFieldTest.cpp
  field/FastMarchingTest.cpp
  roadmap/SphereIndexTest.cpp
  roadmap/SphereRoadmapTest.cpp
  roadmap/SphereRoadmapJoinTest.cpp
  roadmap/SphereRoadmapRepairTest.cpp
  roadmap/PairGeneratorTest.cpp
  roadmap/PairDatasetTest.cpp
  nn/LayersTest.cpp
  nn/TimeNetworkTest.cpp
  nn/ArchitectureTest.cpp
  train/LossTest.cpp
  train/TrainerTest.cpp
  train/EvaluationTest.cpp
  train/TimeFieldModelTest.cpp
  train/PipelineTest.cpp
  model/ModelLoaderTest.cpp
  inference/InferenceParametersTest.cpp
  inference/PathShortcutTest.cpp
  inference/PathRelaxationTest.cpp
  inference/FieldInferenceTest.cpp
  ompl/FMMPlannerTest.cpp
  ompl/ClearanceMotionValidatorTest.cpp
  ompl/PlannerConformanceTest.cpp
  ompl/HNTFieldsTest.cpp
  ompl/MotionMemoTest.cpp
  ompl/HNTFieldsSetupTest.cpp
  ompl/OmplStyleHarnessTest.cpp
  ompl/SpaceInformationSceneTest.cpp
  ompl/TimeFieldObjectiveTest.cpp
  ompl/TravelTimeObjectiveTest.cpp
  ompl/RoadmapSphereSamplerTest.cpp
  render/PictureTest.cpp
  render/ChartsTest.cpp
  render/ArmPicturesTest.cpp)
target_compile_options(ompl_hnt_tests PRIVATE ${OMPL_HNT_WARNINGS})
# The headers nearly every suite includes, parsed once for all of them.
target_precompile_headers(ompl_hnt_tests PRIVATE <gtest/gtest.h> <Eigen/Dense> <ompl/geometric/SimpleSetup.h>
                          <filesystem> <random>)
# src/ for the tests of library-internal pieces (inference/PathRelaxation.h).
target_include_directories(ompl_hnt_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(ompl_hnt_tests PRIVATE OMPL_HNT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/data/robots"
                                                  OMPL_HNT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                                                  OMPL_HNT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                  OMPL_HNT_TEST_CACHE="${CMAKE_CURRENT_BINARY_DIR}/cache"
                                                  OMPL_HNT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ompl_hnt_tests PRIVATE ompl_hnt GTest::gtest_main OpenMP::OpenMP_CXX fcl)
# Tests over 5 s carry the label `slow`, so `ctest -LE slow` is a quick loop.
set(OMPL_HNT_SLOW_UNIT_TESTS "SphereRoadmap.BridgesEveryOneCellDoorOfAMovingAIRoomsMap")
gtest_discover_tests(ompl_hnt_tests DISCOVERY_TIMEOUT 60 TEST_LIST OMPL_HNT_FAST_UNIT_TESTS
                     TEST_FILTER "-${OMPL_HNT_SLOW_UNIT_TESTS}")
gtest_discover_tests(ompl_hnt_tests DISCOVERY_TIMEOUT 60 TEST_LIST OMPL_HNT_SLOW_UNIT_TESTS_FOUND
                     TEST_FILTER "${OMPL_HNT_SLOW_UNIT_TESTS}" PROPERTIES LABELS slow)

# ---- a user's find_package(ompl_hnt) against an install tree -----------------------------------
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 900 LABELS slow)

# ---- the layers, enforced by the build: a layer that includes a header above it does not compile ----
set(OMPL_HNT_LAYER_CHECKS
  "geometry ompl_hnt/geometry/Bounds.h ompl_hnt/scene/Scene.h"
  "nn ompl_hnt/nn/TimeField.h ompl_hnt/field/SpeedField.h"
  "model ompl_hnt/model/ModelLoader.h ompl_hnt/train/Pipeline.h"
  "inference ompl_hnt/inference/FieldInference.h ompl_hnt/ompl/HNTFields.h"
  "ompl ompl_hnt/ompl/HNTFields.h ompl_hnt/render/Picture.h"
  "render ompl_hnt/render/FieldPictures.h ompl_hnt/train/Trainer.h")
foreach(check ${OMPL_HNT_LAYER_CHECKS})
  separate_arguments(check)
  list(GET check 0 layer)
  list(GET check 1 visible)
  list(GET check 2 hidden)
  add_test(NAME layer_${layer}_cannot_include_layers_above
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DROOT=${PROJECT_BINARY_DIR}/layers/${layer}
            "-DINCLUDES=$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>;${OMPL_INCLUDE_DIRS},|>"
            -DVISIBLE=${visible} -DHIDDEN=${hidden} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layers/${layer}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check.cmake)
endforeach()

add_subdirectory(cli)

# ---- planners sharing one field, roadmap and scene across threads (also run under ThreadSanitizer) ----
add_executable(ompl_hnt_concurrency_test ompl/ConcurrentPlanningTest.cpp)
target_compile_options(ompl_hnt_concurrency_test PRIVATE ${OMPL_HNT_WARNINGS})
target_link_libraries(ompl_hnt_concurrency_test PRIVATE ompl_hnt GTest::gtest_main)
gtest_discover_tests(ompl_hnt_concurrency_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS concurrency)
