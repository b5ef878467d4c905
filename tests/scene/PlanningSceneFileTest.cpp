// MoveIt planning-scene and motion-plan-request files, and the errors bad input gets.
#include <gtest/gtest.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/PlanningSceneFile.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "robot/ArmFixtures.h"

namespace ompl_hnt
{
    using namespace test;

    TEST(PlanningSceneFile, LoadsRotatedPrimitivesAndRequests)
    {
        const auto obstacles = loadPlanningScene(kRobots + "/planar3_scene.yaml");
        ASSERT_EQ(obstacles.size(), 2u);
        EXPECT_EQ(obstacles[0].type, Obstacle::Type::Cylinder);
        EXPECT_DOUBLE_EQ(obstacles[0].radius, 0.25);
        EXPECT_DOUBLE_EQ(obstacles[0].height, 1.0);
        // The box is turned 45 degrees about z: a corner now points along the box's diagonal.
        const CollisionWorld world(3, obstacles);
        const Eigen::Vector3d c(2.2, -0.9, 0);
        const Eigen::Vector3d along =
            Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(1, 0, 0);
        EXPECT_NEAR(world.distance(c + along), 1.0 - 0.15, 1e-6);

        const test::TempDir dir;
        const auto robot = planar();
        const std::string request = dir.file("request.yaml", R"(start_state:
  joint_state:
    name: [joint3, joint1, joint2, gripper]
    position: [0.3, 0.1, 0.2, 9]
goal_constraints:
  - joint_constraints:
      - joint_name: joint1
        position: -1
      - joint_name: joint2
        position: -2
      - joint_name: joint3
        position: -3
)");
        const Query q = loadMotionPlanRequest(request, *robot);
        EXPECT_TRUE(q.start.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
        EXPECT_TRUE(q.goal.isApprox(Eigen::Vector3d(-1, -2, -3)));
    }

    TEST(PlanningSceneFile, DocumentsOfTheWrongShapeAreFileErrors)
    {
        const test::TempDir dir;
        for (const std::string& text :
             {std::string(""), std::string("7"), std::string("[1, 2]"), std::string("world: 5"),
              std::string("world: {collision_objects: {a: 1}}"), std::string("world: {collision_objects: 7}"),
              std::string(
                  "world: {collision_objects: [{id: b, primitives: [{type: box, dimensions: [1, 1, 1]}], "
                  "primitive_poses: [{position: [.nan, 0, 0], orientation: [0, 0, 0, 1]}]}]}")})
            EXPECT_NE(errorOf<FileError>([&] { loadPlanningScene(dir.file("scene.yaml", text)); })
                          .find("scene.yaml"),
                      std::string::npos)
                << text;
        const auto robot = planar();
        for (const std::string& text :
             {std::string(""), std::string("goal_constraints: []"), std::string("start_state: 3"),
              std::string("start_state: {joint_state: {name: [j1], position: [0]}}\ngoal_constraints: [5]")})
            EXPECT_NE(
                errorOf<FileError>([&] { loadMotionPlanRequest(dir.file("request.yaml", text), *robot); })
                    .find("request.yaml"),
                std::string::npos)
                << text;
    }

    TEST(PlanningSceneFile, BadInputNamesTheProblem)
    {
        const test::TempDir dir;
        auto sceneWith = [&](const std::string& shape)
        {
            return dir.file("scene.yaml",
                            "world:\n  collision_objects:\n    - id: thing\n      primitives:\n        - " +
                                shape +
                                "\n      primitive_poses:\n        - position: [0, 0, 0]\n          "
                                "orientation: [0, 0, 0, 1]\n");
        };
        EXPECT_NE(
            errorOf<FileError>([&] { loadPlanningScene(sceneWith("{type: cone, dimensions: [1, 1]}")); })
                .find("object 'thing': unknown shape type 'cone'"),
            std::string::npos);
        EXPECT_NE(errorOf<FileError>([&] { loadPlanningScene(sceneWith("{type: box, dimensions: [1, 1]}")); })
                      .find("expected 3 finite numbers"),
                  std::string::npos);
        EXPECT_NE(
            errorOf<FileError>([&] { loadPlanningScene(sceneWith("{type: box, dimensions: [1, -1, 1]}")); })
                .find("must be positive"),
            std::string::npos);
        // A cylinder of negative height (its radius positive) names the file, the line and the object.
        const std::string cylinder = errorOf<FileError>(
            [&] { loadPlanningScene(sceneWith("{type: cylinder, dimensions: [-1, 0.5]}")); });
        EXPECT_NE(cylinder.find(".yaml:"), std::string::npos) << cylinder;
        EXPECT_NE(cylinder.find("cylinder dimensions must be positive"), std::string::npos) << cylinder;
        EXPECT_NE(
            errorOf<FileError>([&] { loadPlanningScene(sceneWith("{type: sphere, dimensions: [1e200]}")); })
                .find("object 'thing': reaches beyond +-1e6"),
            std::string::npos);
        EXPECT_NE(errorOf<FileError>([&] { loadPlanningScene(dir.file("m.yaml", "world: [1, 2\n")); })
                      .find("malformed YAML"),
                  std::string::npos);
        const std::string request = dir.file("r.yaml", R"(start_state:
  joint_state:
    name: [joint1, joint2]
    position: [0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: joint1
        position: 0
)");
        EXPECT_NE(errorOf<FileError>([&] { loadMotionPlanRequest(request, *planar()); })
                      .find("start: no position for joint 'joint3'"),
                  std::string::npos);
        EXPECT_THROW(loadArmScene(planar(), "obstacles.txt"), ArgumentError);
    }
}  // namespace ompl_hnt
