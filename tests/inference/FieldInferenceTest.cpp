// The inference modes on vectors, without OMPL: the trained building's field and roadmap, motions checked
// by the scene.
#include <gtest/gtest.h>

#include "ompl/TrainedBuilding.h"
#include "ompl_hnt/inference/FieldInference.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

namespace
{
    InferenceResult planOne(Inference mode, const Query& query, InferenceOptions options = {})
    {
        const Trained& t = Trained::get();
        options.inference = mode;
        const auto scene = t.scene;
        const FieldInference inference(
            t.field, t.roadmap,
            [scene](const Eigen::VectorXd& a, const Eigen::VectorXd& b)
            { return scene->isSegmentValid(a, b); },
            options);
        return inference.plan({query}, [] { return false; }).front();
    }

    /** The path starts at the start, each motion is free, and a reached path ends at the goal. */
    void expectValid(const InferenceResult& r, const Query& q)
    {
        ASSERT_FALSE(r.path.empty());
        EXPECT_TRUE(r.path.front().isApprox(q.start));
        if (r.reached)
        {
            EXPECT_TRUE(r.path.back().isApprox(q.goal));
        }
        for (std::size_t k = 1; k < r.path.size(); ++k)
            EXPECT_TRUE(Trained::get().scene->isSegmentValid(r.path[k - 1], r.path[k])) << "motion " << k;
    }

    /** In the first room, round its pillar: out of sight, and the briefly trained field's gradient finds
        the way. */
    const Query kInRoom{Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(4.0, 6.0)};

    Query acrossTheBuilding()
    {
        const auto hi = Trained::get().scene->bounds().hi();
        return {Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(hi[0] - 1.5, hi[1] - 1.5)};
    }
}  // namespace

TEST(FieldInference, EveryModeReachesAGoalInTheSameRoom)
{
    for (Inference mode : {Inference::Guided, Inference::Field, Inference::Mpc, Inference::Gradient})
    {
        ASSERT_FALSE(Trained::get().scene->isSegmentValid(kInRoom.start, kInRoom.goal));
        const InferenceResult r = planOne(mode, kInRoom);
        if (mode != Inference::Guided)  // the guided walk may see its way from subgoal to subgoal
        {
            EXPECT_GT(r.steps, 0u) << inferenceName(mode);
        }
        EXPECT_TRUE(r.reached) << inferenceName(mode);
        expectValid(r, kInRoom);
    }
}

TEST(FieldInference, GuidedAndFieldCrossTheBuildingOnTheRoadmapsRoute)
{
    const Query q = acrossTheBuilding();
    ASSERT_FALSE(Trained::get().scene->isSegmentValid(q.start, q.goal));
    for (Inference mode : {Inference::Guided, Inference::Field})
    {
        const InferenceResult r = planOne(mode, q);
        EXPECT_TRUE(r.reached) << inferenceName(mode);
        expectValid(r, q);
    }
}

TEST(FieldInference, AStalledFieldIsRescuedByTheRoadmap)
{
    InferenceOptions impatient;
    impatient.rescuePatience = 1;
    impatient.maxSteps = 2;  // the fronts stop after two steps each: the route must finish
    const Query q = acrossTheBuilding();
    const InferenceResult r = planOne(Inference::Field, q, impatient);
    EXPECT_TRUE(r.reached);
    EXPECT_EQ(r.rescues, 1u);
    EXPECT_EQ(r.rescuedAt.size(), 2);
    expectValid(r, q);
}

TEST(FieldInference, PureFieldModesOutOfStepsGiveTheStartsValidPrefix)
{
    InferenceOptions brief;
    brief.maxSteps = 2;
    const Query q = acrossTheBuilding();
    for (Inference mode : {Inference::Mpc, Inference::Gradient})
    {
        const InferenceResult r = planOne(mode, q, brief);
        EXPECT_FALSE(r.reached) << inferenceName(mode);
        EXPECT_LE(r.steps, 2 * 2 * brief.maxSteps);
        expectValid(r, q);
    }
}

TEST(FieldInference, ShortcuttingDropsStatesWithoutLengtheningThePath)
{
    InferenceOptions raw;
    raw.shortcut = false;
    const Query q = acrossTheBuilding();
    // MPC's path, dense (the guided walk's is the route's few corners already).
    const InferenceResult plain = planOne(Inference::Field, q, raw);
    const InferenceResult shortcut = planOne(Inference::Field, q);
    ASSERT_TRUE(plain.reached && shortcut.reached);
    EXPECT_LT(shortcut.path.size(), plain.path.size());
    auto length = [](const std::vector<Eigen::VectorXd>& p)
    {
        double total = 0;
        for (std::size_t k = 1; k < p.size(); ++k)
            total += (p[k] - p[k - 1]).norm();
        return total;
    };
    EXPECT_LE(length(shortcut.path), length(plain.path) + 1e-9);
}

TEST(FieldInference, RefusesGuidedInferenceWithoutARoadmapAndQueriesOfAnotherDimension)
{
    const Trained& t = Trained::get();
    auto free = [](const Eigen::VectorXd&, const Eigen::VectorXd&) { return true; };
    EXPECT_THROW(FieldInference(t.field, nullptr, free, InferenceOptions{}), ArgumentError);
    const FieldInference inference(t.field, t.roadmap, free, InferenceOptions{});
    EXPECT_THROW(inference.plan({{Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(2, 2, 0)}}, [] { return false; }),
                 ArgumentError);
}
