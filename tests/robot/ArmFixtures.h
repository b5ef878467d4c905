#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "TestUtil.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/Scene.h"

// The robots of the arm tests (data/robots, the shared VAMP arms) and their helpers.
namespace ompl_hnt::test
{
    inline const std::string kRobots = OMPL_HNT_ROBOTS_DIR;
    inline const std::string kPlanar = kRobots + "/planar3.urdf";
    inline const std::string kUr5 = std::string(OMPL_HNT_SHARED_DATA) + "/vamp_mbm/ur5";

    inline std::string readFile(const std::string& path)
    {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    inline UrdfRobotOptions options(const std::string& urdf, const std::string& srdf = "")
    {
        UrdfRobotOptions o;
        o.urdf = urdf;
        o.srdf = srdf;
        return o;
    }

    inline std::shared_ptr<const UrdfRobot> planar(bool selfCollision = true, const std::string& srdf = "")
    {
        UrdfRobotOptions o = options(kPlanar, srdf);
        o.selfCollision = selfCollision;
        return std::make_shared<const UrdfRobot>(o);
    }

    inline std::shared_ptr<const Scene> planarScene(std::vector<Obstacle> obstacles,
                                                    bool selfCollision = true)
    {
        auto robot = planar(selfCollision);
        return std::make_shared<Scene>("test", robot->jointBounds(),
                                       std::make_shared<CollisionWorld>(3, std::move(obstacles)), robot);
    }

    // A copy of the planar arm's URDF with one substring replaced, for the bad-input tests.
    inline std::string brokenUrdf(const TempDir& dir, const std::string& from, const std::string& to)
    {
        std::string text = readFile(kPlanar);
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
        return dir.file("broken.urdf", text);
    }
}  // namespace ompl_hnt::test
