// Training from a user's own OMPL problem: their space and checker, no scene file (trainTimeField(si)).
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "TestUtil.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/SpaceInformationScene.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/util/Random.h"
#include "train/SmallTraining.h"

using namespace ompl_hnt;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** A user's own checker of a 20 x 20 world: a wall across x = 10 with a door at y in [doorLow,
        doorLow + 4], and a disc. It computes its clearance when \e withClearance (its specs say so), and
        counts the states it is handed outside the bounds (a grid checker would read past its grid). */
    class WallChecker : public ob::StateValidityChecker
    {
      public:
        WallChecker(const ob::SpaceInformationPtr& si, bool withClearance, double doorLow = 8)
            : ob::StateValidityChecker(si), doorLow_(doorLow)
        {
            if (withClearance)
                specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
        }

        bool isValid(const ob::State* state) const override
        {
            if (!si_->satisfiesBounds(state))
            {
                ++outside;
                return false;
            }
            return distance(state) > 0;
        }

        double clearance(const ob::State* state) const override { return distance(state); }

        /** The distance from q to the wall and the disc (negative inside). */
        double distance(const Eigen::Vector2d& q) const
        {
            auto box = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi)
            {
                const Eigen::Vector2d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
                const Eigen::Vector2d d = (q - c).cwiseAbs() - h;
                return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
            };
            const double lower = box({9, 0}, {11, doorLow_}), upper = box({9, doorLow_ + 4}, {11, 20});
            const double disc = (q - Eigen::Vector2d(5, 15)).norm() - 2;
            return std::min({lower, upper, disc});
        }

        mutable std::size_t outside = 0;

      private:
        double distance(const ob::State* state) const
        {
            const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
            return distance(Eigen::Vector2d(v->values[0], v->values[1]));
        }

        double doorLow_;
    };

    struct UsersProblem
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<WallChecker> checker;
    };

    UsersProblem usersProblem(bool withClearance, double doorLow = 8)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0, 20);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        auto checker = std::make_shared<WallChecker>(si, withClearance, doorLow);
        si->setStateValidityChecker(checker);
        si->setup();
        return {si, checker};
    }

    /** Solves \e queries from the left of the wall to its right with \e planner on the user's setup, its
        sampling fallback off; counts the exact solutions whose every motion the user's motion validator
        accepts. */
    int solvedAcrossTheWall(const UsersProblem& p, const ob::PlannerPtr& planner, int queries)
    {
        SplitMix64 random(7);
        auto freeState = [&](double xLo, double xHi)
        {
            for (;;)
            {
                const Eigen::Vector2d q(random.uniform(xLo, xHi), random.uniform(0.5, 19.5));
                if (p.checker->distance(q) > 0.3)
                    return q;
            }
        };
        planner->params().setParam("fallback", "0");  // the field and roadmap alone
        int solved = 0;
        for (int i = 0; i < queries; ++i)
        {
            og::SimpleSetup ss(p.si);
            ss.setPlanner(planner);
            const Eigen::Vector2d a = freeState(0.5, 8.5), b = freeState(11.5, 19.5);
            ob::ScopedState<> start(p.si), goal(p.si);
            vectorToState(a, start.get());
            vectorToState(b, goal.get());
            ss.setStartAndGoalStates(start, goal);
            planner->clear();
            if (ss.solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION && ss.getSolutionPath().check())
                ++solved;
        }
        return solved;
    }
}  // namespace

TEST(SpaceInformationScene, TheCheckersOwnClearanceTrainsAFieldHNTFieldsPlansWith)
{
    const UsersProblem p = usersProblem(true);
    const TrainedField trained = trainTimeField(p.si, test::smallPipeline(10));
    EXPECT_EQ(trained.model.scene, kSpaceInformationSceneName);
    EXPECT_GT(trained.roadmap->size(), 4u);
    const auto planner =
        std::make_shared<HNTFields>(p.si, std::make_shared<const TimeField>(trained.model), trained.roadmap);
    EXPECT_GE(solvedAcrossTheWall(p, planner, 20), 19);
    EXPECT_EQ(p.checker->outside, 0u) << "the user's checker was handed states outside the bounds";
}

TEST(SpaceInformationScene, WithoutTheCheckersClearanceItIsEstimatedAlongFixedDirections)
{
    const UsersProblem p = usersProblem(false);
    const auto scene = makeScene(p.si);
    EXPECT_NE(scene->robot().description().find("estimated by sampling"), std::string::npos);
    const double step = p.si->getStateValidityCheckingResolution() * p.si->getMaximumExtent();
    SplitMix64 random(3);
    int valid = 0, near = 0;
    for (int i = 0; i < 300; ++i)
    {
        const Eigen::Vector2d q(random.uniform(0, 20), random.uniform(0, 20));
        const double truth = p.checker->distance(q), estimate = scene->clearance(q);
        EXPECT_EQ(estimate > 0, truth > 0) << q.transpose();
        if (truth <= 0)
            continue;
        ++valid;
        EXPECT_GE(estimate, std::min(truth, 2.0) - step - 1e-9) << q.transpose();  // capped at 2 d_max = 2
        EXPECT_LE(estimate, 2.0 + 1e-9);
        near += estimate <= 1.25 * truth + step;
    }
    EXPECT_GE(near, 0.95 * valid) << "the estimate overshoots the clearance too often";
    EXPECT_EQ(p.checker->outside, 0u);

    const TrainedField trained = trainTimeField(p.si, test::smallPipeline(10));
    const auto planner =
        std::make_shared<HNTFields>(p.si, std::make_shared<const TimeField>(trained.model), trained.roadmap);
    EXPECT_GE(solvedAcrossTheWall(p, planner, 10), 9);
    EXPECT_EQ(p.checker->outside, 0u);
}

TEST(SpaceInformationScene, ASavedModelLoadsByModelPathOnItsSpaceAndIsRefusedOnAnother)
{
    const test::TempDir dir;
    const std::string model = dir.path("users.hnt");
    saveModel(trainTimeField(usersProblem(true).si, test::smallPipeline(10)), model);

    const UsersProblem same = usersProblem(true);
    auto planner = std::make_shared<HNTFields>(same.si);
    planner->params().setParam("model_path", model);
    EXPECT_GE(solvedAcrossTheWall(same, planner, 5), 5);

    const UsersProblem movedDoor = usersProblem(true, 12);
    auto other = std::make_shared<HNTFields>(movedDoor.si);
    other->params().setParam("model_path", model);
    og::SimpleSetup ss(movedDoor.si);
    ss.setPlanner(other);
    ob::ScopedState<> start(movedDoor.si), goal(movedDoor.si);
    vectorToState(Eigen::Vector2d(2, 2), start.get());
    vectorToState(Eigen::Vector2d(18, 2), goal.get());
    ss.setStartAndGoalStates(start, goal);
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::ABORT);
    EXPECT_NE(
        other->setupError().find("trained on a SpaceInformation whose bounds or validity checker differ"),
        std::string::npos)
        << other->setupError();
}
