#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/scene/SceneStatistics.h"

using namespace ompl_hnt;
using ompl_hnt::test::errorOf;

namespace
{
    std::shared_ptr<const SphereRoadmap> roomsRoadmap(int seed = 1, std::size_t nodes = 5000)
    {
        static std::map<std::pair<int, std::size_t>, std::shared_ptr<const SphereRoadmap>> cache;
        auto& r = cache[{seed, nodes}];
        if (!r)
        {
            auto scene = loadScene("gen:rooms2d?rows=3&cols=3&seed=" + std::to_string(seed));
            SphereRoadmapOptions o;
            o.maxNodes = nodes;
            r = SphereRoadmap::build(std::make_shared<SpeedField>(scene), o);
        }
        return r;
    }

    std::vector<char> readBytes(const std::string& path)
    {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    void writeBytes(const std::string& path, const std::vector<char>& bytes)
    {
        std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
}  // namespace

TEST(SphereRoadmap, SpheresAreFreeAndNodesLieOutsideEarlierSpheres)
{
    const auto rm = roomsRoadmap();
    const Scene& scene = rm->field().scene();
    ASSERT_GT(rm->size(), 200u);
    std::mt19937 rng(2);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> unit;
    for (std::uint32_t i = 0; i < rm->size(); ++i)
    {
        for (std::uint32_t j = 0; j < i; ++j)
            ASSERT_GE((rm->centers().col(i) - rm->centers().col(j)).norm(), rm->radii()[j])
                << i << " in " << j;
        // Dense check: the boundary and the inside of every sphere are collision-free.
        for (int k = 0; k < 24; ++k)
        {
            const Eigen::Vector2d dir = Eigen::Vector2d(gauss(rng), gauss(rng)).normalized();
            const double r = rm->radii()[i] * (k < 8 ? 0.999999 : unit(rng));
            ASSERT_GT(scene.clearance(rm->centers().col(i) + r * dir), 0.0) << "sphere " << i;
        }
    }
}

TEST(SphereRoadmap, GraphIsSymmetricWithFreeEdgesAndTravelTimes)
{
    const auto rm = roomsRoadmap();
    const Scene& scene = rm->field().scene();
    for (const auto& e : rm->edges())
    {
        const auto a = rm->centers().col(e.a), b = rm->centers().col(e.b);
        ASSERT_TRUE(scene.isSegmentValid(a, b));
        ASSERT_GE(e.time, (a - b).norm() - 1e-9);  // S* <= 1
        ASSERT_LE(e.time, (a - b).norm() / (rm->field().dMin() / rm->field().dMax()) + 1e-9);
    }
    for (std::uint32_t i = 0; i < rm->size(); i += 7)
        for (const auto& [j, t] : rm->neighbours(i))
        {
            const auto& back = rm->neighbours(j);
            ASSERT_TRUE(std::any_of(back.begin(), back.end(),
                                    [&, i = i, t = t](const auto& x)
                                    { return x.first == i && x.second == t; }));
        }
    const auto from3 = rm->shortestTimes(3), from11 = rm->shortestTimes(11);
    EXPECT_DOUBLE_EQ(from3[11], from11[3]);
    EXPECT_EQ(from3[3], 0.0);
    EXPECT_THROW(rm->shortestTimes(static_cast<std::uint32_t>(rm->size())), ArgumentError);
}

TEST(SphereRoadmap, RoutesAreAsQuickAsDijkstrasOverTheWholeGraph)
{
    const auto rm = roomsRoadmap();
    std::mt19937_64 random(4);
    std::uniform_int_distribution<std::uint32_t> node(0, static_cast<std::uint32_t>(rm->size() - 1));
    for (int k = 0; k < 40; ++k)
    {
        const std::uint32_t a = node(random), b = node(random);
        const auto nodes = rm->route(rm->centers().col(a), rm->centers().col(b));
        double time = 0;
        for (std::size_t i = 1; i < nodes.size(); ++i)
        {
            const auto& next = rm->neighbours(nodes[i - 1]);
            const auto edge =
                std::find_if(next.begin(), next.end(), [&](const auto& e) { return e.first == nodes[i]; });
            ASSERT_NE(edge, next.end()) << "the route follows edges";
            time += edge->second;
        }
        EXPECT_NEAR(time, rm->shortestTimes(nodes.front())[nodes.back()], 1e-9 * (1 + time))
            << a << " -> " << b;
    }
}

TEST(SphereRoadmap, ComponentsAndCoverageMatchTheScene)
{
    for (int seed : {1, 2, 3})
    {
        const auto rm = roomsRoadmap(seed);
        EXPECT_EQ(rm->componentCount(), computeSceneStatistics(rm->field().scene()).components) << seed;
        EXPECT_GE(rm->coverage(4000).fraction, 0.97) << seed;
        EXPECT_FALSE(rm->stats().budgetReached);
    }
    test::TempDir dir;
    const auto split = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,5], "size": [0.5,10]}]})");
    const auto rm = SphereRoadmap::build(std::make_shared<SpeedField>(split));
    EXPECT_EQ(rm->componentCount(), 2);
    EXPECT_EQ(computeSceneStatistics(*split).components, 2);
    std::uint32_t left = 0, right = 0;
    for (std::uint32_t i = 0; i < rm->size(); ++i)
        (rm->centers()(0, i) < 5 ? left : right) = i;
    EXPECT_NE(rm->components()[left], rm->components()[right]);
    EXPECT_TRUE(std::isinf(rm->shortestTimes(left)[right]));
}

// One free pocket of 4e-5 of the bounds: the main phase ends at its sample budget and says so, and the
// coverage estimate is bounded by draws (it had drawn until it found 10,000 free states: 250 million draws,
// 40 s).
TEST(SphereRoadmap, ATinyFreePocketEndsAtStatedBudgets)
{
    test::TempDir dir;
    const auto pocket = loadScene(std::string(OMPL_HNT_TEST_DATA) + "/pocket.json");
    const auto rm = SphereRoadmap::build(std::make_shared<SpeedField>(pocket));
    EXPECT_TRUE(rm->stats().sampleBudgetReached);
    EXPECT_FALSE(rm->stats().budgetReached);
    const SphereRoadmap::Coverage c = rm->coverage(10000);
    EXPECT_EQ(c.draws, SphereRoadmap::kCoverageDrawsPerSample * 10000);
    EXPECT_GT(c.free, 0u);
    EXPECT_LT(c.free, 10000u);
    EXPECT_GT(c.fraction, 0.5);
    EXPECT_LE(c.fraction, 1.0);
    // An open scene ends by its rejection run, well inside the budget.
    const auto open =
        SphereRoadmap::build(std::make_shared<SpeedField>(test::jsonScene(dir, R"({"dimension": 2,
        "bounds": [[0,10],[0,10]], "obstacles": [{"type": "box", "center": [5,5], "size": [1,1]}]})")));
    EXPECT_FALSE(open->stats().sampleBudgetReached);
    EXPECT_EQ(open->coverage(1000).free, 1000u);
}

TEST(SphereRoadmap, OpenSpaceIsCoveredByAFewNodes)
{
    // No obstacle, one far outside the bounds, and very thin bounds: clearance is infinite or larger than
    // the bounds, and a handful of spheres cover all of it.
    test::TempDir dir;
    for (const std::string& json :
         {std::string(R"({"dimension": 2, "bounds": [[0,10],[0,10]], "obstacles": []})"),
          std::string(R"({"dimension": 2, "bounds": [[0,10],[0,10]],
                          "obstacles": [{"type": "box", "center": [1000,1000], "size": [1,1]}]})"),
          std::string(R"({"dimension": 3, "bounds": [[0,10],[0,10],[0,0.01]], "obstacles": []})")})
    {
        const auto rm = SphereRoadmap::build(std::make_shared<SpeedField>(test::jsonScene(dir, json)));
        EXPECT_LE(rm->size(), 10u) << json;
        EXPECT_LE(rm->edges().size(), 50u) << json;
        EXPECT_FALSE(rm->stats().budgetReached) << json;
        EXPECT_EQ(rm->componentCount(), 1) << json;
        EXPECT_DOUBLE_EQ(rm->coverage(2000).fraction, 1.0) << json;
    }
}

TEST(SphereRoadmap, AFragmentedMapStopsTheBridgePhaseAtItsBudget)
{
    // 30 % of the cells blocked at random: hundreds of components, most draws narrow. Without a budget the
    // bridge phase traced segments from every one of its draws (26 s at 400 x 400).
    std::mt19937 random(1);
    std::bernoulli_distribution blocked(0.3);
    std::vector<std::string> rows(150, std::string(150, '.'));
    for (auto& row : rows)
        for (char& cell : row)
            cell = blocked(random) ? '@' : '.';
    test::TempDir dir;
    const auto scene = loadScene(dir.file("fragmented.map", test::mapText(rows)));
    const SphereRoadmapOptions options;
    const auto rm = SphereRoadmap::build(std::make_shared<SpeedField>(scene), options);
    const auto& stats = rm->stats();
    EXPECT_TRUE(stats.bridgeBudgetReached);
    EXPECT_LT(stats.bridgeSamples, static_cast<std::size_t>(options.bridgeSampleFactor * stats.samples));
    EXPECT_GT(rm->componentCount(), 10);
}

TEST(SphereRoadmap, BridgesAPassageTooNarrowForTheMinimumRadius)
{
    // A wall 0.2 thick across the scene with a door 0.3 wide: its clearance (0.15) is below the minimum
    // radius (0.02 x 10), like a one-cell door in a one-cell wall on a 512-cell map at the default 0.001.
    test::TempDir dir;
    const auto slit = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,2.425], "size": [0.2,4.85]},
                      {"type": "box", "center": [5,7.575], "size": [0.2,4.85]}]})");
    const auto field = std::make_shared<SpeedField>(slit);
    SphereRoadmapOptions o;
    o.minRadiusRelative = 0.02;
    o.bridgeSampleFactor = 0;
    EXPECT_EQ(SphereRoadmap::build(field, o)->componentCount(), 2);
    o.bridgeSampleFactor = 4;
    const auto rm = SphereRoadmap::build(field, o);
    EXPECT_EQ(rm->componentCount(), 1);
    EXPECT_GE(rm->stats().bridges, 1u);
    EXPECT_GT(rm->stats().bridgeSamples, 0u);
    const auto route = rm->route(Eigen::Vector2d(2, 5), Eigen::Vector2d(8, 5));
    const bool throughTheSlit = std::any_of(
        route.begin(), route.end(), [&](std::uint32_t i) { return std::abs(rm->centers()(0, i) - 5) < 0.1; });
    EXPECT_TRUE(throughTheSlit);
    for (const auto& e : rm->edges())
        EXPECT_TRUE(std::isfinite(field->segmentTime(rm->centers().col(e.a), rm->centers().col(e.b))));
    for (std::uint32_t i = 0; i < rm->size(); ++i)
        EXPECT_LE(rm->radii()[i], slit->clearance(rm->centers().col(i)) + 1e-12);
}

TEST(SphereRoadmap, ABudgetThatSplitsAConnectedSceneGrowsUntilItsComponentsJoin)
{
    const auto field = std::make_shared<SpeedField>(loadScene("gen:rooms2d?rows=3&cols=3&seed=1"));
    SphereRoadmapOptions fixed;
    fixed.maxNodes = 20;
    fixed.growSeconds = 0;
    const auto split = SphereRoadmap::build(field, fixed);
    ASSERT_GT(split->componentCount(), 1);
    EXPECT_EQ(split->stats().freeSpacePieces, -1);  // not needed: it may not grow
    EXPECT_TRUE(split->componentsMayJoin());
    EXPECT_EQ(split->stats().growthRounds, 0u);

    SphereRoadmapOptions growing = fixed;
    growing.growSeconds = 60;
    const auto joined = SphereRoadmap::build(field, growing);
    EXPECT_EQ(joined->componentCount(), 1);
    EXPECT_EQ(joined->stats().freeSpacePieces, 1);
    EXPECT_GE(joined->stats().growthRounds, 1u);
    EXPECT_LE(joined->size(), SphereRoadmapOptions::kGrowthLimit * fixed.maxNodes + joined->stats().bridges);
    EXPECT_FALSE(joined->componentsMayJoin());
}

TEST(SphereRoadmap, BridgesEveryOneCellDoorOfAMovingAIRoomsMap)
{
    // 64 rooms of 63 x 63 cells, walls one cell thick on every 64th row and column with one-cell doors
    // (clearance 0.5, below the minimum radius 0.512). 28 bridges would only join the 29 pieces; the rest
    // shorten detours.
    const std::string map = std::string(OMPL_HNT_SHARED_DATA) + "/movingai_hog2/rooms/64room_000.map";
    if (!std::filesystem::exists(map))
        GTEST_SKIP() << "no " << map;
    const auto scene = loadScene(map);
    const auto field = std::make_shared<SpeedField>(scene);
    const auto rm = SphereRoadmap::build(field);
    EXPECT_EQ(rm->componentCount(), 1);
    // Whether the polyline from -> route -> to crosses the wall line (coordinate \e across == c) inside
    // the door cell [door, door + 1] along it.
    auto crossesAt =
        [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to, int across, double c, int door)
    {
        std::vector<Eigen::Vector2d> points{from};
        for (const std::uint32_t i : rm->route(from, to))
            points.emplace_back(rm->centers().col(i));
        points.push_back(to);
        for (std::size_t k = 1; k < points.size(); ++k)
        {
            const Eigen::Vector2d &p = points[k - 1], &q = points[k];
            if ((p[across] - c) * (q[across] - c) > 0)
                continue;
            const double t = p[across] == q[across] ? 0.0 : (c - p[across]) / (q[across] - p[across]);
            const double at = p[1 - across] + t * (q[1 - across] - p[1 - across]);
            if (at >= door && at <= door + 1)
                return true;
        }
        return false;
    };
    std::size_t doors = 0, missed = 0;
    for (int wall = 64; wall < 512; wall += 64)
        for (int along = 0; along < 512; ++along)
            for (const bool horizontal : {true, false})
            {
                auto at = [&](double across) {
                    return horizontal ? Eigen::Vector2d(along + 0.5, across)
                                      : Eigen::Vector2d(across, along + 0.5);
                };
                if (!scene->isValid(at(wall + 0.5)))
                    continue;
                ++doors;
                // From either side of the door the route should take it, not a detour through others.
                missed += !crossesAt(at(wall - 4), at(wall + 5), horizontal ? 1 : 0, wall + 0.5, along);
            }
    EXPECT_EQ(doors, 87u);
    // Sampling finds a door by chance: with this seed one is missed (0-1 over seeds 1-4; 5 with half
    // the draws and a node's 20 nearest instead of 40).
    EXPECT_LE(missed, 1u);
}

TEST(SphereRoadmap, RefusesBridgeSettingsThatCannotWork)
{
    const auto field = std::make_shared<SpeedField>(loadScene("gen:rooms2d?rows=2&cols=2&seed=4"));
    SphereRoadmapOptions o;
    o.bridgeSampleFactor = -1;
    EXPECT_THROW(SphereRoadmap::build(field, o), ArgumentError);
    o.bridgeSampleFactor = std::nan("");
    EXPECT_THROW(SphereRoadmap::build(field, o), ArgumentError);
    o = {};
    o.bridgeDetour = 0.5;  // below 1 every narrow draw would be a detour
    EXPECT_THROW(SphereRoadmap::build(field, o), ArgumentError);
}

TEST(SphereRoadmap, SameSeedSameRoadmapAndJoin)
{
    auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=4");
    auto field = std::make_shared<SpeedField>(scene);
    const auto a = SphereRoadmap::build(field), b = SphereRoadmap::build(field);
    EXPECT_EQ(a->centers(), b->centers());
    EXPECT_EQ(a->edges().size(), b->edges().size());
    double t = 0;
    const Eigen::Vector2d q(3.3, 3.3);
    const auto node = a->join(q, &t);
    ASSERT_TRUE(node.has_value());
    EXPECT_TRUE(scene->isSegmentValid(q, a->centers().col(*node)));
    EXPECT_NEAR(t, field->segmentTime(q, a->centers().col(*node)), 1e-12);
}

TEST(SphereRoadmap, RoutesJoinBothEndsAndRefuseUnreachableOnes)
{
    const auto rm = roomsRoadmap();
    const Scene& scene = rm->field().scene();
    const Eigen::Vector2d start(2, 2), goal(27, 27);
    const auto nodes = rm->route(start, goal);
    ASSERT_GE(nodes.size(), 3u);
    EXPECT_TRUE(scene.isSegmentValid(start, rm->centers().col(nodes.front())));
    EXPECT_TRUE(scene.isSegmentValid(rm->centers().col(nodes.back()), goal));
    double along = 0;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
    {
        const auto& next = rm->neighbours(nodes[i]);
        const auto edge =
            std::find_if(next.begin(), next.end(), [&](const auto& e) { return e.first == nodes[i + 1]; });
        ASSERT_NE(edge, next.end());
        along += edge->second;
    }
    EXPECT_NEAR(along, rm->shortestTimes(nodes.front())[nodes.back()], 1e-9);

    test::TempDir dir;
    const auto split = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,5], "size": [0.5,10]}]})");
    const auto halves = SphereRoadmap::build(std::make_shared<SpeedField>(split));
    try
    {
        halves->route(Eigen::Vector2d(2, 5), Eigen::Vector2d(8, 5));
        FAIL() << "no error";
    }
    catch (const ArgumentError& e)
    {
        EXPECT_NE(std::string(e.what()).find("different roadmap components"), std::string::npos) << e.what();
    }
    try
    {
        halves->route(Eigen::Vector2d(5, 5), Eigen::Vector2d(8, 5));  // inside the wall
        FAIL() << "no error";
    }
    catch (const ArgumentError& e)
    {
        EXPECT_NE(std::string(e.what()).find("start (5,5) is outside every roadmap component"),
                  std::string::npos)
            << e.what();
    }
}

// A route's end enters by the quickest sphere holding it, else by the nearest node in sight.
TEST(SphereRoadmap, ARouteEntersByASphereHoldingItsEndElseByTheNearestNodeInSight)
{
    const auto rm = roomsRoadmap();
    const Scene& scene = rm->field().scene();
    FreeStateSampler sampler(rm->field().scenePtr(), 5);
    std::size_t held = 0, inSight = 0;
    for (int k = 0; k < 400; ++k)
    {
        const Eigen::VectorXd q = sampler.sample();
        const auto node = rm->entry(q);
        ASSERT_TRUE(node) << "every free state of the rooms sees a node";
        const auto centre = rm->centers().col(*node);
        bool inside = false;
        for (std::uint32_t i = 0; i < rm->size(); ++i)
            inside = inside || (q - rm->centers().col(i)).norm() < rm->radii()[i];
        if (inside)
        {
            ++held;
            EXPECT_LT((q - centre).norm(), rm->radii()[*node]);
            continue;
        }
        ++inSight;
        ASSERT_TRUE(scene.isSegmentValid(q, centre));
        for (std::uint32_t i = 0; i < rm->size(); ++i)
        {
            if ((q - rm->centers().col(i)).norm() < (q - centre).norm())
            {
                EXPECT_FALSE(scene.isSegmentValid(q, rm->centers().col(i))) << "a nearer node is in sight";
            }
        }
    }
    EXPECT_GT(held, 0u);
    EXPECT_GT(inSight, 0u);
}

TEST(SphereRoadmap, FormatOneFilesStillLoadAndStatisticsSurviveSaving)
{
    // Written by the build before the bridge phase (30 nodes of the 2 x 2 rooms, statistics as a raw struct).
    const auto field = std::make_shared<SpeedField>(loadScene("gen:rooms2d?rows=2&cols=2&seed=1"));
    const auto old = SphereRoadmap::load(std::string(OMPL_HNT_TEST_DATA) + "/roadmap_format1.hntr", field);
    EXPECT_EQ(old->size(), 30u);
    EXPECT_TRUE(old->stats().budgetReached);
    EXPECT_GT(old->stats().samples, 30u);
    EXPECT_EQ(old->stats().bridges, 0u);

    test::TempDir dir;
    SphereRoadmapOptions o;
    o.minRadiusRelative = 0.02;  // the slit scene of the bridge test: a roadmap with bridges
    const auto slit = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,2.425], "size": [0.2,4.85]},
                      {"type": "box", "center": [5,7.575], "size": [0.2,4.85]}]})");
    const auto rm = SphereRoadmap::build(std::make_shared<SpeedField>(slit), o);
    rm->save(dir.path("bridged.hntr"));
    const auto back = SphereRoadmap::load(dir.path("bridged.hntr"), rm->fieldPtr());
    EXPECT_EQ(back->stats().bridges, rm->stats().bridges);
    EXPECT_EQ(back->stats().bridgeSamples, rm->stats().bridgeSamples);
    EXPECT_EQ(back->stats().samples, rm->stats().samples);
    EXPECT_EQ(back->stats().seconds, rm->stats().seconds);
}

TEST(SphereRoadmap, SavesAndLoadsAndRejectsBadFiles)
{
    test::TempDir dir;
    const auto rm = roomsRoadmap();
    const std::string path = dir.path("rooms.hntr");
    rm->save(path);
    const auto back = SphereRoadmap::load(path, rm->fieldPtr());
    EXPECT_EQ(back->centers(), rm->centers());
    EXPECT_EQ(back->radii(), rm->radii());
    EXPECT_EQ(back->componentCount(), rm->componentCount());
    EXPECT_EQ(back->shortestTimes(5), rm->shortestTimes(5));

    const std::vector<char> bytes = readBytes(path);
    auto corrupt = bytes;
    corrupt[bytes.size() / 2] ^= 0x40;
    writeBytes(dir.path("corrupt.hntr"), corrupt);
    EXPECT_NE(errorOf<FileError>([&] { SphereRoadmap::load(dir.path("corrupt.hntr"), rm->fieldPtr()); })
                  .find("corrupt"),
              std::string::npos);
    writeBytes(dir.path("short.hntr"), std::vector<char>(bytes.begin(), bytes.begin() + 100));
    EXPECT_NE(errorOf<FileError>([&] { SphereRoadmap::load(dir.path("short.hntr"), rm->fieldPtr()); })
                  .find("truncated"),
              std::string::npos);
    auto version = bytes;
    version[8] = 9;
    writeBytes(dir.path("v9.hntr"), version);
    EXPECT_NE(errorOf<FileError>([&] { SphereRoadmap::load(dir.path("v9.hntr"), rm->fieldPtr()); })
                  .find("version 9"),
              std::string::npos);
    EXPECT_NE(errorOf<FileError>(
                  [&] { SphereRoadmap::load(dir.file("foreign.hntr", "GIF89a......"), rm->fieldPtr()); })
                  .find("not an ompl_hnt roadmap"),
              std::string::npos);
    const auto other = std::make_shared<SpeedField>(loadScene("gen:rooms2d?rows=2&cols=3&seed=1"));
    EXPECT_NE(errorOf<FileError>([&] { SphereRoadmap::load(path, other); }).find("bounds differ"),
              std::string::npos);

    // A failed save leaves nothing behind, and an existing file untouched.
    EXPECT_THROW(rm->save(dir.path("no/such/dir/x.hntr")), FileError);
    std::filesystem::permissions(dir.root(),
                                 std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    if (::geteuid() != 0)  // root writes anyway
    {
        EXPECT_THROW(rm->save(path), FileError);
    }
    std::filesystem::permissions(dir.root(), std::filesystem::perms::owner_all);
    EXPECT_EQ(readBytes(path), bytes);
    for (const auto& entry : std::filesystem::directory_iterator(dir.root()))
        EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
}

namespace
{
    /** \e bytes of a BinaryWriter file with \e value written over the first occurrence of \e old in its
       payload and the payload's FNV-1a checksum made right again: a file whose checksum holds but whose
       content lies. */
    std::vector<char> withValueReplaced(std::vector<char> bytes, double old, double value)
    {
        const std::size_t header = 8 + 4 + 8, end = bytes.size() - 8;
        char from[sizeof(double)], to[sizeof(double)];
        std::memcpy(from, &old, sizeof old);
        std::memcpy(to, &value, sizeof value);
        const auto at = std::search(bytes.begin() + header, bytes.begin() + end, from, from + sizeof from);
        EXPECT_NE(at, bytes.begin() + end) << old;
        std::copy(to, to + sizeof to, at);
        std::uint64_t hash = 1469598103934665603ull;
        for (std::size_t i = header; i < end; ++i)
            hash = (hash ^ static_cast<unsigned char>(bytes[i])) * 1099511628211ull;
        std::memcpy(bytes.data() + end, &hash, sizeof hash);
        return bytes;
    }
}  // namespace

TEST(SphereRoadmap, AFileWhoseChecksumHoldsButWhoseValuesCannotBeIsRefused)
{
    test::TempDir dir;
    const auto rm = roomsRoadmap();
    const std::string path = dir.path("rooms.hntr");
    rm->save(path);
    const std::vector<char> bytes = readBytes(path);
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<std::pair<std::string, std::vector<char>>> lies{
        {"an infinite edge time", withValueReplaced(bytes, rm->edges().front().time, inf)},
        {"a NaN radius", withValueReplaced(bytes, rm->radii()[3], std::nan(""))},
        {"a negative radius", withValueReplaced(bytes, rm->radii()[3], -1.0)},
        {"a centre outside the bounds", withValueReplaced(bytes, rm->centers()(0, 2), 1e6)}};
    for (const auto& [what, lie] : lies)
    {
        writeBytes(dir.path("lie.hntr"), lie);
        const std::string message =
            errorOf<FileError>([&] { SphereRoadmap::load(dir.path("lie.hntr"), rm->fieldPtr()); });
        EXPECT_NE(message.find("lie.hntr"), std::string::npos) << what << ": " << message;
        EXPECT_EQ(message.find("corrupt"), std::string::npos) << what << ": the checksum holds; " << message;
    }
}

TEST(SphereRoadmap, BadInputIsRefused)
{
    auto field = std::make_shared<SpeedField>(loadScene("gen:rooms2d?rows=2&cols=2&seed=1"));
    SphereRoadmapOptions none;
    none.maxNodes = 0;
    EXPECT_THROW(SphereRoadmap::build(field, none), ArgumentError);
    test::TempDir dir;
    const auto solid = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,5], "size": [12,12]}]})");
    try
    {
        SphereRoadmap::build(std::make_shared<SpeedField>(solid));
        FAIL() << "no error";
    }
    catch (const ArgumentError& e)
    {
        EXPECT_NE(std::string(e.what()).find("no free space"), std::string::npos) << e.what();
    }
}

TEST(SphereRoadmap, ThreeDimensionalBuilding)
{
    auto scene = loadScene("gen:building3d?floors=2&rows=2&cols=2&seed=1");
    SphereRoadmapOptions o;
    o.maxNodes = 3000;
    const auto rm = SphereRoadmap::build(std::make_shared<SpeedField>(scene), o);
    EXPECT_EQ(rm->size(), 3000u);
    EXPECT_TRUE(rm->stats().budgetReached);
    // Both floors hold nodes, and they connect through the slab opening.
    std::uint32_t low = 0, high = 0;
    for (std::uint32_t i = 0; i < rm->size(); ++i)
        (rm->centers()(2, i) < 3.0 ? low : high) = i;
    EXPECT_LT(rm->centers()(2, low), 3.0);
    EXPECT_GT(rm->centers()(2, high), 3.0);
    EXPECT_TRUE(std::isfinite(rm->shortestTimes(low)[high]));
}
