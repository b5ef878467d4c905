#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include <functional>
#include <random>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/RoadmapSphereSampler.h"
#include "ompl_hnt/ompl/SceneSpace.h"

using namespace ompl_hnt;
namespace ob = ompl::base;

namespace
{
    struct World
    {
        std::shared_ptr<const Scene> scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=5");
        std::shared_ptr<const SphereRoadmap> roadmap =
            SphereRoadmap::build(std::make_shared<SpeedField>(scene));
        ob::SpaceInformationPtr si = makeSpaceInformation(scene);
    };
}  // namespace

namespace
{
    // Chi-square per degree of freedom of draw() against uniform over the union of the spheres, on a 12 x 12
    // grid whose expected counts come from a million uniform points.
    double chiSquarePerDof(const World& s, const std::function<Eigen::VectorXd()>& draw)
    {
        constexpr int kCells = 12;
        const Bounds& b = s.scene->bounds();
        auto cellOf = [&](const Eigen::VectorXd& q)
        {
            const Eigen::VectorXd u = (q - b.lo()).cwiseQuotient(b.extents()) * kCells;
            return std::min(kCells - 1, static_cast<int>(u[1])) * kCells +
                   std::min(kCells - 1, static_cast<int>(u[0]));
        };
        std::vector<double> area(kCells * kCells, 0.0), seen(kCells * kCells, 0.0);
        std::mt19937_64 rng(9);
        std::uniform_real_distribution<double> ux(b.lo()[0], b.hi()[0]), uy(b.lo()[1], b.hi()[1]);
        double inside = 0;
        for (int k = 0; k < 1000000; ++k)
        {
            const Eigen::Vector2d q(ux(rng), uy(rng));
            if (s.roadmap->index().contains(q))
            {
                area[cellOf(q)] += 1;
                inside += 1;
            }
        }
        constexpr int kSamples = 60000;
        for (int k = 0; k < kSamples; ++k)
        {
            const Eigen::VectorXd q = draw();
            EXPECT_TRUE(b.contains(q));
            EXPECT_TRUE(s.roadmap->index().contains(q));
            seen[cellOf(q)] += 1;
        }
        double chi2 = 0;
        int dof = -1;
        for (int c = 0; c < kCells * kCells; ++c)
        {
            const double expected = kSamples * area[c] / inside;
            if (expected < 5)
                continue;
            chi2 += (seen[c] - expected) * (seen[c] - expected) / expected;
            ++dof;
        }
        EXPECT_GT(dof, 100);
        return chi2 / dof;
    }
}  // namespace

TEST(RoadmapSphereSampler, UniformOverTheUnionOfSpheres)
{
    // OMPL seeds its generators from the clock: at the 99.9 % quantile one run in a thousand would fail by
    // chance. Each test runs in its own process (gtest_discover_tests), so the seed here comes first.
    ompl::RNG::setSeed(7);
    World s;
    RoadmapSphereSampler sampler(s.si->getStateSpace().get(), s.roadmap, 0.0);
    EXPECT_LT(chiSquarePerDof(s, [&] { return sampler.sampleUnion(); }), 1.35);  // 99.9% quantile ~1.3
}

TEST(RoadmapSphereSampler, TheUniformityTestHasPower)
{
    // Spheres by volume without the 1/m overlap correction over-sample overlaps: the same test rejects it.
    World s;
    const SphereRoadmap& rm = *s.roadmap;
    std::vector<double> cumulative;
    for (std::uint32_t i = 0; i < rm.size(); ++i)
        cumulative.push_back((cumulative.empty() ? 0.0 : cumulative.back()) + rm.radii()[i] * rm.radii()[i]);
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u;
    auto naive = [&]
    {
        while (true)
        {
            const auto i = static_cast<std::size_t>(
                std::upper_bound(cumulative.begin(), cumulative.end(), u(rng) * cumulative.back()) -
                cumulative.begin());
            const double angle = 6.283185307179586 * u(rng),
                         r = rm.radii()[std::min(i, rm.size() - 1)] * std::sqrt(u(rng));
            const Eigen::VectorXd q = rm.centers().col(std::min(i, rm.size() - 1)) +
                                      r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
            if (s.scene->bounds().contains(q))
                return q;
        }
    };
    EXPECT_GT(chiSquarePerDof(s, naive), 2.0);
}

TEST(RoadmapSphereSampler, NearAndGaussianStayInBoundsAndNear)
{
    World s;
    RoadmapSphereSampler sampler(s.si->getStateSpace().get(), s.roadmap, 0.1);
    ob::ScopedState<> near(s.si), out(s.si);
    vectorToState(Eigen::Vector2d(5, 5), near.get());
    for (int k = 0; k < 2000; ++k)
    {
        sampler.sampleUniformNear(out.get(), near.get(), 1.5);
        const Eigen::VectorXd q = stateToVector(out.get(), 2);
        EXPECT_LE((q - Eigen::Vector2d(5, 5)).cwiseAbs().maxCoeff(), 1.5 + 1e-9);
        EXPECT_TRUE(s.scene->bounds().contains(q));
        sampler.sampleGaussian(out.get(), near.get(), 0.5);
        EXPECT_TRUE(s.scene->bounds().contains(stateToVector(out.get(), 2)));
    }
    EXPECT_THROW(RoadmapSphereSampler(s.si->getStateSpace().get(), s.roadmap, 1.5), ArgumentError);
}

TEST(RoadmapSphereSampler, PlugsIntoOmplThroughAllocators)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    World s;
    s.si->setValidStateSamplerAllocator(roadmapValidStateSamplerAllocator(s.roadmap));
    auto space = s.si->getStateSpace();
    space->setStateSamplerAllocator(roadmapSphereSamplerAllocator(s.roadmap));
    auto vs = s.si->allocValidStateSampler();
    EXPECT_EQ(vs->getName(), "roadmap_sphere");
    ob::ScopedState<> st(s.si);
    for (int k = 0; k < 500; ++k)
    {
        ASSERT_TRUE(vs->sample(st.get()));
        ASSERT_TRUE(s.si->isValid(st.get()));
    }
    EXPECT_TRUE(std::dynamic_pointer_cast<RoadmapSphereSampler>(space->allocStateSampler()) != nullptr);

    ompl::geometric::SimpleSetup ss(s.si);
    ss.setPlanner(std::make_shared<ompl::geometric::PRM>(s.si));
    ob::ScopedState<> a(s.si), g(s.si);
    vectorToState(Eigen::Vector2d(2, 2), a.get());
    vectorToState(Eigen::Vector2d(17, 17), g.get());
    ss.setStartAndGoalStates(a, g);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    space->clearStateSamplerAllocator();
}
