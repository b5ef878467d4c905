// A user's own OMPL problem trained with trainTimeField(si): OMPL's 2D planner-test grids
// (tests/resources/env*.txt) with a checker written as OMPL's harness writes it (a state is valid when its
// grid cell is 0; no clearance, so the plugin estimates it by sampling) and OMPL's discrete motion validator.
// It trains with the library's defaults, then plans random queries between free cells with HNTFields (trained
// field and roadmap) and RRTConnect side by side; every path is re-checked by the user's motion validator.
// Usage: ompl_hnt_users_problem ENV.txt [--queries N (100)] [--time-limit S (1)] [--epochs N (1)]   (prints
// JSON)
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/SpaceInformationScene.h"
#include "ompl_hnt/util/Random.h"
#include "ompl_hnt/util/Statistics.h"

using namespace ompl_hnt;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** OMPL's test grid: "discretization(cells): W H", start and end lines, "environment:", then H rows of
        W values (0 free). */
    struct Grid
    {
        int width = 0, height = 0;
        std::vector<int> cells;  // row y, column x at y * width + x
        bool blocked(int x, int y) const { return cells[static_cast<std::size_t>(y) * width + x] != 0; }
    };

    Grid readGrid(const std::string& path)
    {
        std::ifstream in(path);
        std::string word;
        Grid g;
        if (!(in >> word >> g.width >> g.height) || g.width <= 0 || g.height <= 0 || g.width > 10000 ||
            g.height > 10000)
            throw FileError(path, "expected 'discretization(cells): W H' with 1 <= W, H <= 10000");
        while (in >> word && word != "environment:")
        {
        }
        g.cells.resize(static_cast<std::size_t>(g.width) * g.height);
        for (int& c : g.cells)
            if (!(in >> c))
                throw FileError(path, "fewer than W x H cells");
        return g;
    }

    /** The checker as OMPL's 2D harness writes it: the cell under the state. */
    class GridChecker : public ob::StateValidityChecker
    {
      public:
        GridChecker(const ob::SpaceInformationPtr& si, const Grid& grid)
            : ob::StateValidityChecker(si), grid_(grid)
        {
        }

        bool isValid(const ob::State* state) const override
        {
            const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            const int x = static_cast<int>(v[0]), y = static_cast<int>(v[1]);
            if (x < 0 || y < 0 || x >= grid_.width || y >= grid_.height)
            {
                ++outside;
                return false;
            }
            ++calls;
            return !grid_.blocked(x, y);
        }

        mutable std::size_t calls = 0, outside = 0;

      private:
        const Grid& grid_;
    };

    struct Run
    {
        int solved = 0, invalid = 0;
        std::vector<double> seconds, lengths;
    };

    nlohmann::json summary(const Run& r, int queries)
    {
        return {{"success_rate", static_cast<double>(r.solved) / queries},
                {"invalid_paths", r.invalid},
                {"time_median_s", r.seconds.empty() ? 0.0 : median(r.seconds)},
                {"length_median", r.lengths.empty() ? 0.0 : median(r.lengths)}};
    }
}  // namespace

int main(int argc, char** argv)
{
    if (argc < 2 || std::string(argv[1]) == "--help")
    {
        std::fprintf(stderr,
                     "usage: ompl_hnt_users_problem ENV.txt [--queries N] [--time-limit S] [--epochs N]\n");
        return 2;
    }
    int queries = 100, epochs = 1;
    double limit = 1.0;
    for (int i = 2; i + 1 < argc; i += 2)
    {
        const std::string option = argv[i];
        if (option == "--queries")
            queries = std::max(1, std::stoi(argv[i + 1]));
        else if (option == "--epochs")
            epochs = std::max(1, std::stoi(argv[i + 1]));
        else
            limit = std::stod(argv[i + 1]);
    }
    try
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const Grid grid = readGrid(argv[1]);
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0);
        bounds.setHigh(0, grid.width - 1e-9);
        bounds.setHigh(1, grid.height - 1e-9);
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        auto checker = std::make_shared<GridChecker>(si, grid);
        si->setStateValidityChecker(checker);
        si->setup();

        const auto t0 = std::chrono::steady_clock::now();
        PipelineOptions options;
        options.progress = true;
        options.trainer.epochs = static_cast<std::size_t>(epochs);
        const TrainedField trained = trainTimeField(si, options);
        const double trainSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::size_t trainingCalls = checker->calls;

        const std::vector<std::pair<std::string, ob::PlannerPtr>> planners{
            {"HNTFields", std::make_shared<HNTFields>(si, std::make_shared<const TimeField>(trained.model),
                                                      trained.roadmap)},
            {"RRTConnect", std::make_shared<og::RRTConnect>(si)}};
        std::vector<Run> runs(planners.size());
        SplitMix64 random(11);
        auto freeCell = [&]
        {
            for (;;)
            {
                const int x = static_cast<int>(random.uniform() * grid.width),
                          y = static_cast<int>(random.uniform() * grid.height);
                if (!grid.blocked(x, y))
                    return Eigen::Vector2d(x + 0.5, y + 0.5);
            }
        };
        double firstPlan = -1;
        for (int q = 0; q < queries; ++q)
        {
            const Eigen::Vector2d a = freeCell(), b = freeCell();
            for (std::size_t p = 0; p < planners.size(); ++p)
            {
                og::SimpleSetup ss(si);
                ss.setPlanner(planners[p].second);
                ob::ScopedState<> start(si), goal(si);
                vectorToState(a, start.get());
                vectorToState(b, goal.get());
                ss.setStartAndGoalStates(start, goal);
                planners[p].second->clear();
                const auto s0 = std::chrono::steady_clock::now();
                const bool exact = ss.solve(limit) == ob::PlannerStatus::EXACT_SOLUTION;
                const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
                if (!exact)
                    continue;
                if (!ss.getSolutionPath().check())
                {
                    ++runs[p].invalid;
                    continue;
                }
                ++runs[p].solved;
                runs[p].seconds.push_back(s);
                runs[p].lengths.push_back(ss.getSolutionPath().length());
                if (p == 0 && firstPlan < 0)
                    firstPlan = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            }
        }
        nlohmann::json result{{"env", argv[1]},
                              {"cells", {grid.width, grid.height}},
                              {"queries", queries},
                              {"time_limit_s", limit},
                              {"clearance", makeScene(si)->robot().description()},
                              {"epochs", epochs},
                              {"train_s", trainSeconds},
                              {"roadmap_s", trained.roadmap->stats().seconds},
                              {"pairs_s", trained.pairSeconds},
                              {"roadmap_nodes", trained.roadmap->size()},
                              {"roadmap_components", trained.roadmap->componentCount()},
                              {"checker_calls_in_training", trainingCalls},
                              {"states_outside_the_bounds", checker->outside},
                              {"train_to_first_plan_s", firstPlan},
                              {"planners", nlohmann::json::object()}};
        for (std::size_t p = 0; p < planners.size(); ++p)
            result["planners"][planners[p].first] = summary(runs[p], queries);
        std::printf("%s\n", result.dump(2).c_str());
    }
    catch (const Error& e)
    {
        std::fprintf(stderr, "ompl_hnt_users_problem: %s\n", e.what());
        return 2;
    }
}
