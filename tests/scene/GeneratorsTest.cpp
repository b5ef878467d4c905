#include <gtest/gtest.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/Generators.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/scene/SceneStatistics.h"

using namespace ompl_hnt;

namespace
{
    bool sameObstacles(const Scene& a, const Scene& b)
    {
        const auto& x = a.world().obstacles();
        const auto& y = b.world().obstacles();
        if (x.size() != y.size())
            return false;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (x[i].type != y[i].type || x[i].center != y[i].center || x[i].size != y[i].size ||
                x[i].radius != y[i].radius)
                return false;
        return true;
    }

    std::string errorOf(const std::string& spec)
    {
        try
        {
            loadScene(spec);
        }
        catch (const ArgumentError& e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(Generators, Rooms2DSameSeedSameSceneOtherSeedOtherScene)
{
    const auto a = loadScene("gen:rooms2d?rows=3&cols=4&seed=7");
    const auto b = loadScene("gen:rooms2d?rows=3&cols=4&seed=7");
    const auto c = loadScene("gen:rooms2d?rows=3&cols=4&seed=8");
    EXPECT_TRUE(sameObstacles(*a, *b));
    EXPECT_FALSE(sameObstacles(*a, *c));
    EXPECT_EQ(a->bounds().hi(), Eigen::Vector2d(40, 30));
}

TEST(Generators, Rooms2DEveryRoomIsReachable)
{
    for (int seed = 1; seed <= 6; ++seed)
    {
        const auto scene = loadScene("gen:rooms2d?rows=3&cols=3&furniture=6&seed=" + std::to_string(seed));
        const SceneStatistics s = computeSceneStatistics(*scene, 600);
        EXPECT_EQ(s.components, 1) << "seed " << seed;
        EXPECT_GT(s.freeFraction, 0.6);
        EXPECT_LT(s.freeFraction, 0.97);
        // Every room centre region has free space.
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                EXPECT_TRUE(scene->isValid(Eigen::Vector2d(c * 10 + 1.2, r * 10 + 1.2))) << r << "," << c;
    }
}

TEST(Generators, Rooms2DOptionsChangeTheLayout)
{
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&room=20&door=3&wall=1&furniture=0&seed=1");
    EXPECT_EQ(scene->bounds().hi(), Eigen::Vector2d(40, 40));
    // Without furniture only walls remain: 4 outer, and 4 inner walls each cut by one or two doors.
    EXPECT_GE(scene->obstacleCount(), 4u + 4u * 2u);
    EXPECT_LE(scene->obstacleCount(), 4u + 4u * 3u);
    for (const auto& o : scene->world().obstacles())
        EXPECT_EQ(o.type, Obstacle::Type::Box);
    EXPECT_FALSE(scene->isValid(Eigen::Vector2d(0.5, 20)));  // outer wall, 1 thick
}

TEST(Generators, Building3DFloorsConnectThroughSlabOpenings)
{
    for (int seed = 1; seed <= 3; ++seed)
    {
        const auto scene = loadScene("gen:building3d?floors=3&rows=2&cols=2&seed=" + std::to_string(seed));
        EXPECT_EQ(scene->dimension(), 3u);
        EXPECT_DOUBLE_EQ(scene->bounds().hi()[2], 9.0);
        const SceneStatistics s = computeSceneStatistics(*scene, 96);
        EXPECT_EQ(s.components, 1) << "seed " << seed;
        // Slabs separate floors: the middle of a slab is blocked somewhere, free elsewhere (the opening).
        int blocked = 0;
        for (double x = 0.5; x < 16; x += 1.0)
            for (double y = 0.5; y < 16; y += 1.0)
                blocked += !scene->isValid(Eigen::Vector3d(x, y, 3.0));
        EXPECT_GT(blocked, 200);
        EXPECT_LT(blocked, 256);
    }
}

TEST(Generators, BadParametersAreNamed)
{
    EXPECT_NE(errorOf("gen:rooms2d?rows=3&colums=3").find("unknown parameter 'colums'"), std::string::npos);
    EXPECT_NE(errorOf("gen:rooms2d?rows=three").find("'rows' must be a non-negative integer"),
              std::string::npos);
    EXPECT_NE(errorOf("gen:rooms2d?rows=2.5").find("'rows'"), std::string::npos);
    EXPECT_NE(errorOf("gen:rooms2d?rows=0").find("rows and cols"), std::string::npos);
    EXPECT_NE(errorOf("gen:rooms2d?rows=2&rows=3").find("given twice"), std::string::npos);
    EXPECT_NE(errorOf("gen:rooms2d?door=9").find("room must be at least wall + 3 x door = 27.4"),
              std::string::npos);
    EXPECT_NE(errorOf("gen:rooms2d?radius=1.5").find("radius"), std::string::npos);
    EXPECT_NE(errorOf("gen:rooms2d?seed").find("needs a value"), std::string::npos);
    EXPECT_NE(errorOf("gen:building3d?floors=0").find("floors"), std::string::npos);
    EXPECT_NE(errorOf("gen:building3d?storey=1").find("storey"), std::string::npos);
    EXPECT_NE(errorOf("gen:castle").find("unknown generator 'gen:castle'"), std::string::npos);
}

// Walls thicker than the doors can leave a room no interior: the generator refuses the parameters by name
// and value before it builds a box of no size (the 3D slab's opening) or a scene of several components.
TEST(Generators, WallsThatLeaveNoRoomAreRefusedByParameter)
{
    for (const std::string spec :
         {"gen:building3d?wall=2&door=0.5&room=3.5", "gen:rooms2d?wall=2&door=0.5&room=3.5"})
    {
        const std::string error = errorOf(spec);
        EXPECT_NE(error.find("room=3.5"), std::string::npos) << error;
        EXPECT_NE(error.find("wall=2"), std::string::npos) << error;
        EXPECT_NE(error.find("door=0.5"), std::string::npos) << error;
        EXPECT_EQ(error.find("non-positive"), std::string::npos) << error;
    }
    EXPECT_NE(errorOf("gen:rooms2d?wall=-1").find("wall=-1"), std::string::npos);
    EXPECT_NE(errorOf("gen:building3d?slab=0").find("slab=0"), std::string::npos);
}
