// Times the pipeline stages on real maps and generated scenes, side by side in one process:
// scene loading, clearance queries (1 vs all threads), speed-grid sampling, fast marching, FMM planning.
// Usage: ompl_hnt_stage_costs [--data DIR] [--out PREFIX]   (writes PREFIX.json and PREFIX.md)
#include <omp.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/ompl/FMMPlanner.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Statistics.h"

using namespace ompl_hnt;
using Clock = std::chrono::steady_clock;

namespace
{
    template <typename F>
    double seconds(F&& f)
    {
        const auto start = Clock::now();
        f();
        return std::chrono::duration<double>(Clock::now() - start).count();
    }

    double clearanceSeconds(const SpeedField& field, const Eigen::MatrixXd& points, int threads)
    {
        omp_set_num_threads(threads);
        Eigen::VectorXd speeds;
        Eigen::MatrixXd gradients;
        const double t = seconds([&] { field.evaluate(points, speeds, &gradients); });
        omp_set_num_threads(omp_get_num_procs());
        return t;
    }

    double fmmPlannerMedian(const std::shared_ptr<const Scene>& scene,
                            const std::shared_ptr<const SpeedField>& field, int queries)
    {
        auto si = makeSpaceInformation(scene);
        auto planner = std::make_shared<FMMPlanner>(si, field, defaultFmmResolution(*scene));
        planner->setup();
        FreeStateSampler sampler(scene, 7, field->dMin());
        std::vector<double> times;
        for (int k = 0; k < queries; ++k)
        {
            ompl::geometric::SimpleSetup ss(si);
            ompl::base::ScopedState<> a(si), b(si);
            vectorToState(sampler.sample(), a.get());
            vectorToState(sampler.sample(), b.get());
            ss.setStartAndGoalStates(a, b);
            planner->clear();
            ss.setPlanner(planner);
            ss.solve(10.0);
            times.push_back(ss.getLastPlanComputationTime());
        }
        return median(times);
    }

    nlohmann::json measure(const std::string& spec)
    {
        std::shared_ptr<const Scene> scene;
        const double load = seconds([&] { scene = loadScene(spec); });
        auto field = std::make_shared<const SpeedField>(scene);
        FreeStateSampler sampler(scene, 1);
        Eigen::MatrixXd points(static_cast<Eigen::Index>(scene->dimension()), 100000);
        for (Eigen::Index i = 0; i < points.cols(); ++i)
            points.col(i) = sampler.uniform();
        const double one = clearanceSeconds(*field, points, 1);
        const double all = clearanceSeconds(*field, points, omp_get_num_procs());
        const int resolution = defaultFmmResolution(*scene);
        std::optional<FastMarching> fm;
        const double sampling = seconds([&] { fm.emplace(*field, resolution); });
        const Eigen::VectorXd source = FreeStateSampler(scene, 3, field->dMin()).sample();
        const double solve = seconds([&] { fm->solve(source); });
        return {{"scene", std::filesystem::path(spec).filename().string()},
                {"obstacles", scene->obstacleCount()},
                {"load_s", load},
                {"speed_query_us_1_thread", 1e6 * one / points.cols()},
                {"speed_query_us_all_threads", 1e6 * all / points.cols()},
                {"threads", omp_get_num_procs()},
                {"fmm_grid", fm->grid().counts()},
                {"fmm_speed_sampling_s", sampling},
                {"fmm_solve_s", solve},
                {"fmm_planner_median_s", fmmPlannerMedian(scene, field, 10)}};
    }

    std::string markdown(const nlohmann::json& rows, const std::string& command)
    {
        std::ostringstream md;
        md << "# Foundation stage costs\n\nCommand: `" << command << "`\n\n"
           << "| scene | obstacles | load [s] | S* query, 1 thread [µs] | S* query, " << rows[0]["threads"]
           << " threads [µs] | FMM grid | S* grid [s] | FMM solve [s] | FMM planner median [s] |\n"
           << "|---|---:|---:|---:|---:|---|---:|---:|---:|\n";
        md.precision(3);
        for (const auto& r : rows)
            md << "| " << r["scene"].get<std::string>() << " | " << r["obstacles"] << " | "
               << r["load_s"].get<double>() << " | " << r["speed_query_us_1_thread"].get<double>() << " | "
               << r["speed_query_us_all_threads"].get<double>() << " | " << r["fmm_grid"].dump() << " | "
               << r["fmm_speed_sampling_s"].get<double>() << " | " << r["fmm_solve_s"].get<double>() << " | "
               << r["fmm_planner_median_s"].get<double>() << " |\n";
        return md.str();
    }
}  // namespace

int main(int argc, char** argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::string data = "../shared/data", out = "benchmarks/results/stage_costs/stage_costs";
    std::string command = "ompl_hnt_stage_costs";
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string key = argv[i];
        (key == "--data" ? data : key == "--out" ? out : command) = argv[i + 1];
        command += " " + key + " " + argv[i + 1];
    }
    std::vector<std::string> specs{"gen:rooms2d?rows=3&cols=3&seed=1", "gen:rooms2d?rows=6&cols=6&seed=1",
                                   "gen:building3d?floors=2&rows=2&cols=2&seed=1"};
    for (const char* map : {"movingai_hog2/mapf/room-64-64-16.map", "movingai_hog2/mapf/den312d.map",
                            "movingai_hog2/da2/ht_chantry.map", "movingai_hog2/mazes/maze512-4-0.map"})
        if (std::filesystem::exists(data + "/" + map))
            specs.push_back(data + "/" + map);
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& spec : specs)
    {
        std::fprintf(stderr, "measuring %s\n", spec.c_str());
        rows.push_back(measure(spec));
    }
    writeStreamAtomically(out + ".json", [&](std::ostream& o) { o << rows.dump(2) << "\n"; });
    writeStreamAtomically(out + ".md", [&](std::ostream& o) { o << markdown(rows, command); });
    std::printf("%s", markdown(rows, command).c_str());
}
