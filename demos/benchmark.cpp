// HNTFields, RRTConnect and LazyPRM in ompl::tools::Benchmark on one query, writing OMPL's .log; turn it into
// a database with `ompl_benchmark_statistics hntfields.log -d hntfields.db` (Debian's ompl-demos) and look at
// it in Planner Arena. Usage: benchmark [SCENE [MODEL.hnt [LOG]]]
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <ompl/util/Console.h>

#include "Demo.h"
#include "ompl_hnt/ompl/SceneSpace.h"

int main(int argc, char** argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const demo::Model model = demo::loadOrTrain(std::min(argc, 3), argv);
    auto si = ompl_hnt::makeSpaceInformation(model.scene);
    ompl::geometric::SimpleSetup ss(si);
    demo::setCornerQuery(ss, *model.scene);

    ompl::tools::Benchmark benchmark(ss, "hntfields_demo");
    benchmark.addPlanner(std::make_shared<ompl_hnt::HNTFields>(si, model.field, model.roadmap));
    benchmark.addPlanner(std::make_shared<ompl::geometric::RRTConnect>(si));
    benchmark.addPlanner(std::make_shared<ompl::geometric::LazyPRM>(si));
    ompl::tools::Benchmark::Request request;
    request.maxTime = 5.0;
    request.runCount = 10;
    request.displayProgress = false;
    request.saveConsoleOutput = false;
    benchmark.benchmark(request);
    const std::string log = argc > 3 ? argv[3] : "hntfields.log";
    benchmark.saveResultsToFile(log.c_str());

    for (const auto& planner : benchmark.getRecordedExperimentData().planners)
    {
        int solved = 0;
        for (const auto& run : planner.runs)
            solved += run.at("solved BOOLEAN") == "1";
        std::cout << planner.name << ": " << solved << "/" << planner.runs.size() << " solved\n";
        if (planner.name == "geometric_HNTFields" && solved != static_cast<int>(planner.runs.size()))
            return 1;
    }
    std::cout << "wrote " << log << "\n";
    return 0;
}
