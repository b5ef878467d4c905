#include <gtest/gtest.h>

#include <cmath>

#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "robot/ArmFixtures.h"

using namespace ompl_hnt;

namespace
{
    // The planar 3-link arm among two boxes: a roadmap of a few nodes ends in several components.
    std::shared_ptr<const SpeedField> planarField()
    {
        return std::make_shared<SpeedField>(
            test::planarScene({Obstacle::box(Eigen::Vector3d(1.2, 0.9, 0), Eigen::Vector3d(0.4, 0.4, 1)),
                               Obstacle::box(Eigen::Vector3d(-1.0, -1.1, 0), Eigen::Vector3d(0.4, 0.4, 1))}));
    }

    SphereRoadmapOptions fewNodes()
    {
        SphereRoadmapOptions o;
        o.maxNodes = 12;
        o.neighbours = 2;
        o.bridgeSampleFactor = 0;
        return o;
    }
}  // namespace

TEST(SphereRoadmapJoin, AnArmsSplitRoadmapIsJoinedBySearchesBetweenItsComponents)
{
    const auto field = planarField();
    SphereRoadmapOptions off = fewNodes();
    off.joinSearchFactor = 0;
    const auto split = SphereRoadmap::build(field, off);
    ASSERT_GT(split->componentCount(), 1);
    EXPECT_EQ(split->stats().joinSearches, 0u);

    const auto joined = SphereRoadmap::build(field, fewNodes());
    EXPECT_EQ(joined->componentCount(), 1);
    EXPECT_EQ(joined->stats().joinSearches, static_cast<std::size_t>(split->componentCount() - 1));
    EXPECT_EQ(joined->stats().joins, joined->stats().joinSearches);
    EXPECT_EQ(joined->size(), split->size() + joined->stats().joinNodes);
    EXPECT_FALSE(joined->componentsMayJoin());
    // Every connection's node is free and every edge passes the scene's own check, with a finite time.
    const Scene& scene = field->scene();
    for (std::uint32_t i = 0; i < joined->size(); ++i)
        EXPECT_TRUE(scene.isValid(joined->centers().col(i)));
    for (const auto& e : joined->edges())
    {
        EXPECT_TRUE(scene.isSegmentValid(joined->centers().col(e.a), joined->centers().col(e.b)));
        EXPECT_TRUE(std::isfinite(e.time));
    }
    // A route between nodes of the old components now exists.
    const auto& c = split->components();
    const auto other = std::find_if(c.begin(), c.end(), [&](int k) { return k != c[0]; }) - c.begin();
    EXPECT_NO_THROW(joined->route(split->centers().col(0), split->centers().col(other)));
}

TEST(SphereRoadmapJoin, ComponentsNoSearchJoinsAreBelievedSeparateUnlessTimeRanOut)
{
    const auto field = planarField();
    SphereRoadmapOptions tiny = fewNodes();
    tiny.joinSearchFactor = 1e-9;  // no extension at all
    const auto searched = SphereRoadmap::build(field, tiny);
    ASSERT_GT(searched->componentCount(), 1);
    EXPECT_GT(searched->stats().joinSearches, 0u);
    EXPECT_EQ(searched->stats().joins, 0u);
    EXPECT_FALSE(searched->componentsMayJoin());

    SphereRoadmapOptions noTime = fewNodes();
    noTime.growSeconds = 0;
    const auto unsearched = SphereRoadmap::build(field, noTime);
    ASSERT_GT(unsearched->componentCount(), 1);
    EXPECT_TRUE(unsearched->stats().joinBudgetReached);
    EXPECT_TRUE(unsearched->componentsMayJoin());
}

TEST(SphereRoadmapJoin, ABadSearchFactorIsRefused)
{
    SphereRoadmapOptions o = fewNodes();
    o.joinSearchFactor = -1;
    EXPECT_THROW(SphereRoadmap::build(planarField(), o), ArgumentError);
    o.joinSearchFactor = std::nan("");
    EXPECT_THROW(SphereRoadmap::build(planarField(), o), ArgumentError);
}
