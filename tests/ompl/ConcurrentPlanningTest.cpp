// Users plan from several threads at once (MoveIt plans in parallel, each planning context with its own
// SpaceInformation): planners that share one scene, roadmap and field must not race. CI also runs this file
// under ThreadSanitizer (scripts/sanitize). One SpaceInformation shared by threads is not tested: OMPL's
// motion validators, ours as its own, count valid and invalid motions in plain integers.
#include <gtest/gtest.h>
#include <ompl/geometric/SimpleSetup.h>

#include <thread>

#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"

using namespace ompl_hnt;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr int kPlannerThreads = 8;
    constexpr int kQueriesPerThread = 4;

    /** What every thread shares: a 2x2-room building, its roadmap and an untrained field (the guided planner
        leans on the roadmap; races do not depend on how well the field is trained). */
    struct Shared
    {
        std::shared_ptr<const Scene> scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=3");
        std::shared_ptr<const SpeedField> speed = std::make_shared<SpeedField>(scene);
        std::shared_ptr<const SphereRoadmap> roadmap = SphereRoadmap::build(speed);
        std::shared_ptr<const TimeField> field;

        Shared()
        {
            nn::Architecture a;
            a.frequencies = 8;
            a.blocks = 1;
            a.headWidth = 16;
            TimeFieldModel model = TimeFieldModel::fromNetwork(nn::TimeNetwork<float>(a), scene->bounds(),
                                                               speed->dMin(), speed->dMax());
            model.scene = scene->name();
            model.sceneFingerprint = scene->fingerprint();
            field = std::make_shared<TimeField>(std::move(model));
        }
    };

    std::vector<Query> queries(const Shared& shared, unsigned seed, int count)
    {
        FreeStateSampler sampler(shared.scene, seed, shared.speed->dMin());
        std::vector<Query> out;
        for (int i = 0; i < count; ++i)
            out.push_back({sampler.sample(), sampler.sample()});
        return out;
    }

    ob::ScopedState<> state(const ob::SpaceInformationPtr& si, const Eigen::VectorXd& q)
    {
        ob::ScopedState<> s(si);
        for (int i = 0; i < q.size(); ++i)
            s[i] = q[i];
        return s;
    }

    /** What one planning thread saw: how many exact solutions, and how many of their paths were invalid. */
    struct Outcome
    {
        int exact = 0;
        int invalid = 0;
    };

    Outcome planInOneThread(const Shared& shared, const std::string& inference,
                            const std::vector<Query>& mine)
    {
        Outcome outcome;
        const auto si = makeSpaceInformation(shared.scene);
        og::SimpleSetup ss(si);
        auto planner = std::make_shared<HNTFields>(si, shared.field, shared.roadmap);
        planner->setInference(inference);
        ss.setPlanner(planner);
        for (const auto& q : mine)
        {
            ss.clear();
            ss.setStartAndGoalStates(state(si, q.start), state(si, q.goal));
            if (ss.solve(20.0) != ob::PlannerStatus::EXACT_SOLUTION)
                continue;
            ++outcome.exact;
            const og::PathGeometric& path = ss.getSolutionPath();
            if (!path.check())
                ++outcome.invalid;
        }
        return outcome;
    }
}  // namespace

TEST(ConcurrentPlanning, EightPlannersAndABatchShareOneFieldRoadmapAndSceneAndEveryPathIsValid)
{
    const Shared shared;
    std::vector<std::vector<Query>> perThread;
    for (int t = 0; t < kPlannerThreads; ++t)
        perThread.push_back(queries(shared, 100 + t, kQueriesPerThread));
    const auto batchQueries = queries(shared, 99, 2 * kQueriesPerThread);

    std::vector<Outcome> outcomes(kPlannerThreads);
    std::vector<InferenceResult> batch;
    std::vector<std::thread> threads;
    for (int t = 0; t < kPlannerThreads; ++t)
        threads.emplace_back(
            [&, t] { outcomes[t] = planInOneThread(shared, t % 2 == 0 ? "guided" : "mpc", perThread[t]); });
    threads.emplace_back(
        [&]
        {
            HNTFields planner(makeSpaceInformation(shared.scene), shared.field, shared.roadmap);
            planner.setup();
            batch = planner.planBatch(batchQueries, ob::timedPlannerTerminationCondition(60.0));
        });
    for (auto& thread : threads)
        thread.join();

    for (int t = 0; t < kPlannerThreads; ++t)
    {
        EXPECT_EQ(outcomes[t].invalid, 0) << "thread " << t;
        if (t % 2 == 0)  // the roadmap has one component: guided inference arrives every time
        {
            EXPECT_EQ(outcomes[t].exact, kQueriesPerThread) << "guided thread " << t;
        }
    }
    ASSERT_EQ(batch.size(), batchQueries.size());
    for (std::size_t i = 0; i < batch.size(); ++i)
    {
        EXPECT_TRUE(batch[i].reached) << "batched query " << i;
        const auto& path = batch[i].path;
        for (std::size_t k = 1; k < path.size(); ++k)
            EXPECT_TRUE(shared.scene->isSegmentValid(path[k - 1], path[k])) << "batched query " << i;
    }
}
