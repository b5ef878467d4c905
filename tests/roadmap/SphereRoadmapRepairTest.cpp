#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"

using namespace ompl_hnt;

namespace
{
    // Two rooms of a 10 x 10 square, a wall between them at x = 5 with a door from y = 4 to 6, and the same
    // rooms with the door closed.
    constexpr const char* kWall = R"({"type": "box", "center": [5,2], "size": [0.5,4]},
                                     {"type": "box", "center": [5,8], "size": [0.5,4]})";

    std::shared_ptr<const SpeedField> rooms(const test::TempDir& dir, bool doorClosed)
    {
        const std::string door = doorClosed ? R"(, {"type": "box", "center": [5,5], "size": [0.5,2.2]})" : "";
        return std::make_shared<SpeedField>(test::jsonScene(
            dir, std::string(R"({"dimension": 2, "bounds": [[0,10],[0,10]], "obstacles": [)") + kWall + door +
                     "]}"));
    }

    void expectFreeIn(const SphereRoadmap& roadmap, const Scene& scene)
    {
        for (std::uint32_t i = 0; i < roadmap.size(); ++i)
            EXPECT_LE(roadmap.radii()[i], scene.clearance(roadmap.centers().col(i)) + 1e-12);
        for (const auto& e : roadmap.edges())
        {
            EXPECT_TRUE(scene.isSegmentValid(roadmap.centers().col(e.a), roadmap.centers().col(e.b)));
            EXPECT_TRUE(std::isfinite(e.time));
        }
    }
}  // namespace

TEST(SphereRoadmapRepair, NothingChangedKeepsEveryNodeAndEdge)
{
    test::TempDir dir;
    const auto field = rooms(dir, false);
    const auto old = SphereRoadmap::build(field);
    const auto same = SphereRoadmap::repair(*old, field);
    EXPECT_EQ(same->stats().keptNodes, old->size());
    EXPECT_EQ(same->stats().droppedNodes, 0u);
    EXPECT_EQ(same->stats().keptEdges, old->edges().size());
    EXPECT_EQ(same->stats().droppedEdges, 0u);
    EXPECT_EQ(same->componentCount(), old->componentCount());
}

TEST(SphereRoadmapRepair, ClosingADoorSplitsTheRoadmapAndOpeningItJoinsItAgain)
{
    test::TempDir dir;
    const auto open = rooms(dir, false);
    const auto closed = rooms(dir, true);
    const auto before = SphereRoadmap::build(open);
    ASSERT_EQ(before->componentCount(), 1);

    const auto shut = SphereRoadmap::repair(*before, closed);
    EXPECT_EQ(shut->componentCount(), 2);
    EXPECT_GT(shut->stats().droppedNodes, 0u);
    EXPECT_GT(shut->stats().keptNodes, shut->stats().droppedNodes);
    EXPECT_GT(shut->stats().droppedEdges, 0u);
    EXPECT_FALSE(shut->componentsMayJoin());
    expectFreeIn(*shut, closed->scene());
    EXPECT_THROW(shut->route(Eigen::Vector2d(2, 5), Eigen::Vector2d(8, 5)), ArgumentError);

    const auto reopened = SphereRoadmap::repair(*shut, open);
    EXPECT_EQ(reopened->componentCount(), 1);
    EXPECT_EQ(reopened->stats().droppedNodes, 0u);
    EXPECT_GT(reopened->edges().size(), reopened->stats().keptEdges) << "none across the doorway";
    expectFreeIn(*reopened, open->scene());
    EXPECT_NO_THROW(reopened->route(Eigen::Vector2d(2, 5), Eigen::Vector2d(8, 5)));
}

TEST(SphereRoadmapRepair, PiecesApartAreNotSearchedForAJoinWhenTheCapOnNewNodesStoppedIt)
{
    test::TempDir dir;
    SphereRoadmapOptions options;
    options.maxNodes = 40;
    const auto before = SphereRoadmap::build(rooms(dir, false), options);
    ASSERT_EQ(before->componentCount(), 1);
    const auto shut = SphereRoadmap::repair(*before, rooms(dir, true), options);
    ASSERT_TRUE(shut->stats().budgetReached) << "the cap on new nodes did not stop the repair";
    EXPECT_EQ(shut->componentCount(), 2);
    EXPECT_EQ(shut->stats().freeSpacePieces, 2);
    EXPECT_FALSE(shut->componentsMayJoin());
    EXPECT_EQ(shut->stats().joinSearches, 0u);
}

TEST(SphereRoadmapRepair, ItsNewNodesAreWhereTheEditIs)
{
    test::TempDir dir;
    const auto open = rooms(dir, false);
    const auto closed = rooms(dir, true);
    const auto before = SphereRoadmap::build(open);
    const auto shut = SphereRoadmap::repair(*before, closed);
    ASSERT_GT(shut->stats().repackedNodes, 0u);
    // Nodes past the kept ones are new; those packed where the edit is come first, in the balls twice as wide
    // as the old spheres the door narrowed (the rooms' corners, 7 from the door, are not among them).
    const std::size_t first = shut->stats().keptNodes, count = shut->stats().repackedNodes;
    std::size_t near = 0, far = 0;
    for (std::size_t i = first; i < first + count; ++i)
    {
        const double d = (shut->centers().col(static_cast<Eigen::Index>(i)) - Eigen::Vector2d(5, 5)).norm();
        near += d < 3.5;
        far += d >= 6;
    }
    EXPECT_EQ(far, 0u);
    EXPECT_GE(4 * near, 3 * count);
}

TEST(SphereRoadmapRepair, OtherBoundsAreRefused)
{
    test::TempDir dir;
    const auto old = SphereRoadmap::build(rooms(dir, false));
    const auto wider = std::make_shared<SpeedField>(
        test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,12],[0,10]], "obstacles": []})"));
    EXPECT_THROW(SphereRoadmap::repair(*old, wider), ArgumentError);
}
