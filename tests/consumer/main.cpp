// A user's program against the installed package, built with the compiler's default flags (and once more
// under AddressSanitizer): it trains a small field, saves it, loads it back in one
// call, and calls every public function that takes or returns Eigen objects by value, so a mismatch of
// Eigen's alignment between the library and its users fails here.
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/SimpleSetup.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <ompl_hnt/ompl/HNTFields.h>
#include <ompl_hnt/ompl/SceneSpace.h>
#include <ompl_hnt/ompl/SpaceInformationScene.h>
#include <ompl_hnt/scene/SceneLoader.h>
#include <ompl_hnt/train/ModelFiles.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    int failures = 0;

    void expect(bool ok, const char* what)
    {
        if (!ok)
        {
            std::cerr << "consumer: FAILED: " << what << "\n";
            ++failures;
        }
    }

    std::string trainSmallModel(const std::shared_ptr<const ompl_hnt::Scene>& scene, const std::string& dir)
    {
        ompl_hnt::PipelineOptions options;
        options.roadmap.maxNodes = 2000;
        options.pairs.pairs = 2000;
        options.trainer.epochs = 2;
        options.trainer.batch = 500;
        options.architecture.frequencies = 8;
        options.architecture.headWidth = 16;
        ompl_hnt::TrainedField trained = ompl_hnt::trainTimeField(scene, options);
        const std::string path = dir + "/rooms.hnt";
        ompl_hnt::saveModel(trained, path);
        return path;
    }

    void queryTheField(const ompl_hnt::TimeField& field)
    {
        const Eigen::VectorXd a = Eigen::Vector2d(2, 2), b = Eigen::Vector2d(17, 17);
        Eigen::VectorXd ga, gb;
        const double t = field.timeAndGradients(a, b, &ga, &gb);
        expect(std::isfinite(t) && t > 0 && field.time(a, b) == t, "TimeField::time");
        expect(ga.size() == 2 && gb.size() == 2 && ga.allFinite(), "TimeField gradients");
        Eigen::MatrixXd A(2, 3), B(2, 3);
        A << 2, 3, 4, 2, 3, 4;
        B << 17, 16, 15, 17, 16, 15;
        const Eigen::VectorXd T = field.times(A, B);
        Eigen::VectorXd T2;
        Eigen::MatrixXd GA, GB;
        field.timesAndGradients(A, B, T2, &GA, &GB);
        expect(T.size() == 3 && T.isApprox(T2) && GA.cols() == 3 && GB.allFinite(), "TimeField batches");
        const ompl_hnt::TimeFieldModel& m = field.model();
        const Eigen::VectorXd centre = m.centre();
        expect(centre.size() == 2, "TimeFieldModel::centre");
    }

    void planInSimpleSetup(const ompl_hnt::LoadedModel& model)
    {
        og::SimpleSetup ss(ompl_hnt::makeSpaceInformation(model.scene));
        auto planner =
            std::make_shared<ompl_hnt::HNTFields>(ss.getSpaceInformation(), model.field, model.roadmap);
        ss.setPlanner(planner);
        ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
        {
            const Eigen::VectorXd q = Eigen::Vector2d(2, 2);
            ompl_hnt::vectorToState(q, start.get());
            ompl_hnt::vectorToState(Eigen::Vector2d(17, 17), goal.get());
        }
        {
            const Eigen::VectorXd back = ompl_hnt::stateToVector(start.get(), 2);
            expect(back.isApprox(Eigen::Vector2d(2, 2)), "stateToVector");
        }
        ss.setStartAndGoalStates(start, goal);
        expect(ss.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION, "SimpleSetup plans with HNTFields");
        {
            const auto usersScene = ompl_hnt::makeScene(ss.getSpaceInformation());
            expect(usersScene->isValid(Eigen::Vector2d(2, 2)) && !usersScene->isValid(Eigen::Vector2d(-1, 2)),
                   "makeScene(si) checks validity through the user's checker and the bounds");
        }

        std::vector<ompl_hnt::Query> queries = {{Eigen::Vector2d(2, 2), Eigen::Vector2d(17, 17)},
                                                {Eigen::Vector2d(17, 2), Eigen::Vector2d(2, 17)}};
        {
            const std::vector<ompl_hnt::InferenceResult> results =
                planner->planBatch(queries, ob::timedPlannerTerminationCondition(10.0));
            expect(results.size() == 2 && results[0].reached && results[1].reached, "planBatch");
            ompl_hnt::InferenceResult copy = results[1];
            expect(copy.path.front().isApprox(Eigen::Vector2d(17, 2)), "InferenceResult path");
        }
    }

    void planByName(const std::string& modelPath, const std::shared_ptr<const ompl_hnt::Scene>& scene)
    {
        og::SimpleSetup ss(ompl_hnt::makeSpaceInformation(scene));
        ss.setPlanner(ompl_hnt::hntFieldsAllocator(modelPath)(ss.getSpaceInformation()));
        ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
        start[0] = start[1] = 2;
        goal[0] = goal[1] = 17;
        ss.setStartAndGoalStates(start, goal);
        expect(ss.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION, "hntFieldsAllocator plans");
    }
}  // namespace

int main(int argc, char** argv)
{
    const std::string dir = argc > 1 ? argv[1] : ".";
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto scene = ompl_hnt::loadScene("gen:rooms2d?rows=2&cols=2&seed=1");
    const std::string path = trainSmallModel(scene, dir);
    const ompl_hnt::LoadedModel model = ompl_hnt::loadModel(scene, path);
    expect(model.field && model.roadmap && model.speed, "loadModel loads field, roadmap and speed field");
    queryTheField(*model.field);
    planInSimpleSetup(model);
    planByName(path, scene);
    std::cout << "consumer: " << (failures ? "FAILED" : "ok") << "\n";
    return failures ? 1 : 0;
}
