// The roadmap stage, measured: per scene the sphere roadmap (nodes, coverage, build time), 50,000 training
// pairs (generation time), the validity of their bounds against fast-marching ground truth, and PRM with
// OMPL's default valid-state sampler against PRM with the roadmap-sphere sampler, same queries, same limit.
// Usage: ompl_hnt_roadmap_bench [--data DIR] [--out PREFIX] [--queries N] [--time-limit S] [--checks N]
// (PRM runs at 1 s and 0.01 s unless --time-limit names one limit)
#include <omp.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/ompl/RoadmapSphereSampler.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Parse.h"
#include "ompl_hnt/util/Statistics.h"

using namespace ompl_hnt;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Settings
    {
        std::string data = "../shared/data", out = "benchmarks/results/roadmap/roadmap";
        int queries = 50, checks = 200;
        std::vector<double> timeLimits{1.0, 0.01};
    };

    template <typename F>
    double seconds(F&& f)
    {
        const auto start = std::chrono::steady_clock::now();
        f();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    // \e paper: the same pairs with the paper's lower bound (graph time not divided by the stretch).
    nlohmann::json checkBounds(const SpeedField& field, const PairDataset& pairs, const PairDataset& paper,
                               int checks)
    {
        // Twice the default resolution: FMM's own error on short pairs must not pass for a bound violation.
        const FastMarching fm(field, 2 * defaultFmmResolution(field.scene()));
        // FMM cannot resolve times across a few cells (its source is seeded by one cell's straight-line
        // times): pairs shorter than four cells are left out of the check, and counted.
        const double tooShort = 4.0 * fm.grid().spacing().maxCoeff();
        int upper = 0, lower = 0, paperLower = 0, compared = 0, skipped = 0;
        std::vector<double> ratio, lowerRatio;
        const auto step = static_cast<Eigen::Index>(pairs.size() / static_cast<std::size_t>(checks));
        for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(pairs.size()) && compared < checks; i += step)
        {
            if ((pairs.goal.col(i) - pairs.start.col(i)).norm() < tooShort)
            {
                ++skipped;
                continue;
            }
            const double truth =
                fm.solve(pairs.goal.col(i).cast<double>())->time(pairs.start.col(i).cast<double>());
            if (!std::isfinite(truth) || truth <= 0)
                continue;
            ++compared;
            upper += pairs.upper[i] >= 0.98 * truth;
            lower += pairs.lower[i] <= truth;
            paperLower += paper.lower[i] <= truth;
            ratio.push_back(pairs.upper[i] / truth);
            lowerRatio.push_back(pairs.lower[i] / truth);
        }
        return {{"checked", compared},
                {"skipped_shorter_than_4_cells", skipped},
                {"upper_valid_share", static_cast<double>(upper) / compared},
                {"lower_valid_share", static_cast<double>(lower) / compared},
                {"paper_lower_valid_share", static_cast<double>(paperLower) / compared},
                {"lower_over_fmm_median", median(lowerRatio)},
                {"upper_over_fmm_median", median(ratio)},
                {"upper_over_fmm_min", *std::min_element(ratio.begin(), ratio.end())}};
    }

    // Success of PRM on the same random queries, with and without the sphere sampler.
    nlohmann::json comparePrm(const std::shared_ptr<const SphereRoadmap>& roadmap, const Settings& s)
    {
        const auto scene = roadmap->field().scenePtr();
        FreeStateSampler sampler(scene, 77, roadmap->field().dMin());
        std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> queries;
        for (int k = 0; k < s.queries; ++k)
            queries.emplace_back(sampler.sample(), sampler.sample());
        nlohmann::json out;
        for (const double limit : s.timeLimits)
            for (const bool spheres : {false, true})
            {
                auto si = makeSpaceInformation(scene);
                if (spheres)
                    si->setValidStateSamplerAllocator(roadmapValidStateSamplerAllocator(roadmap));
                int solved = 0;
                std::vector<double> times;
                for (const auto& [a, b] : queries)
                {
                    og::SimpleSetup ss(si);
                    ss.setPlanner(std::make_shared<og::PRM>(si));
                    ob::ScopedState<> sa(si), sb(si);
                    vectorToState(a, sa.get());
                    vectorToState(b, sb.get());
                    ss.setStartAndGoalStates(sa, sb);
                    solved += ss.solve(limit) == ob::PlannerStatus::EXACT_SOLUTION;
                    times.push_back(ss.getLastPlanComputationTime());
                }
                out[std::to_string(limit).substr(0, 4)]
                   [spheres ? "prm_sphere_sampler" : "prm_default_sampler"] = {
                       {"success_rate", static_cast<double>(solved) / s.queries},
                       {"time_median_s", median(times)}};
            }
        return out;
    }

    nlohmann::json measure(const std::string& spec, std::size_t nodes, const Settings& s, bool prm)
    {
        const auto scene = loadScene(spec);
        const auto field = std::make_shared<const SpeedField>(scene);
        SphereRoadmapOptions o;
        o.maxNodes = nodes;
        const auto roadmap = SphereRoadmap::build(field, o);
        PairOptions po;  // the node-drawn pairs only, as committed in roadmap.md (defaults add free pairs)
        po.pairs = 50000;
        po.freeShare = 0;
        PairDataset pairs;
        const double pairSeconds = seconds([&] { pairs = PairGenerator(roadmap).generate(po); });
        po.lowerStretch = 1;
        const PairDataset paper = PairGenerator(roadmap).generate(po);
        nlohmann::json row{{"scene", std::filesystem::path(spec).filename().string()},
                           {"node_budget", nodes},
                           {"nodes", roadmap->size()},
                           {"edges", roadmap->edges().size()},
                           {"components", roadmap->componentCount()},
                           {"coverage", roadmap->coverage(10000).fraction},
                           {"build_time_s", roadmap->stats().seconds},
                           {"pairs", pairs.size()},
                           {"pair_time_s", pairSeconds},
                           {"bounds", checkBounds(*field, pairs, paper, s.checks)}};
        if (prm)
            row["prm"] = comparePrm(roadmap, s);
        return row;
    }

    std::string markdown(const nlohmann::json& rows, const std::string& command, const Settings& s)
    {
        std::ostringstream md;
        md.precision(3);
        md << "# Sphere roadmap, training pairs and the sphere sampler\n\nCommand: `" << command << "`  \n"
           << "Machine: " << omp_get_num_procs() << " cores. Pairs: 50,000 per scene (defaults: 30% near). "
           << "Bounds checked on " << s.checks
           << " pairs per scene against FMM at twice its default resolution (pairs shorter than four FMM "
              "cells "
              "left out: FMM cannot resolve them). T_lb divides the graph time by the roadmap's stretch "
              "(PairOptions::lowerStretch); the paper's T_lb does not.\n\n"
           << "| scene | budget | nodes | edges | comp. | coverage | build [s] | 50k pairs [s] | T_ub >= "
              "0.98 T_FMM | "
              "T_lb <= T_FMM | paper's T_lb <= T_FMM | median T_lb/T_FMM | median T_ub/T_FMM | min "
              "T_ub/T_FMM "
              "|\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        for (const auto& r : rows)
            md << "| " << r["scene"].get<std::string>() << " | " << r["node_budget"] << " | " << r["nodes"]
               << " | " << r["edges"] << " | " << r["components"] << " | " << r["coverage"].get<double>()
               << " | " << r["build_time_s"].get<double>() << " | " << r["pair_time_s"].get<double>() << " | "
               << r["bounds"]["upper_valid_share"].get<double>() << " | "
               << r["bounds"]["lower_valid_share"].get<double>() << " | "
               << r["bounds"]["paper_lower_valid_share"].get<double>() << " | "
               << r["bounds"]["lower_over_fmm_median"].get<double>() << " | "
               << r["bounds"]["upper_over_fmm_median"].get<double>() << " | "
               << r["bounds"]["upper_over_fmm_min"].get<double>() << " |\n";
        md << "\nPRM (OMPL), " << s.queries
           << " random queries per scene (clearance > d_min), the same queries "
           << "for both samplers: OMPL's default valid-state sampler vs the roadmap-sphere sampler (10% "
              "uniform). "
           << "The roadmap is built beforehand (its time is in the table above).\n\n"
           << "| scene | limit [s] | default: success | default: median [s] | spheres: success | spheres: "
              "median [s] |\n"
           << "|---|---:|---:|---:|---:|---:|\n";
        for (const auto& r : rows)
            if (r.contains("prm"))
                for (const auto& [limit, p] : r["prm"].items())
                {
                    md << "| " << r["scene"].get<std::string>() << " | " << limit << " | "
                       << p["prm_default_sampler"]["success_rate"].get<double>() << " | "
                       << p["prm_default_sampler"]["time_median_s"].get<double>() << " | "
                       << p["prm_sphere_sampler"]["success_rate"].get<double>() << " | "
                       << p["prm_sphere_sampler"]["time_median_s"].get<double>() << " |\n";
                }
        return md.str();
    }
}  // namespace

int main(int argc, char** argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    Settings s;
    std::string command = "ompl_hnt_roadmap_bench";
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string key = argv[i], value = argv[i + 1];
        command += " " + key + " " + value;
        if (key == "--data")
            s.data = value;
        else if (key == "--out")
            s.out = value;
        else if (key == "--queries")
            s.queries = static_cast<int>(parseNumber(value).value_or(50));
        else if (key == "--checks")
            s.checks = static_cast<int>(parseNumber(value).value_or(200));
        else if (key == "--time-limit")
            s.timeLimits = {parseNumber(value).value_or(1.0)};
        else
        {
            std::fprintf(stderr, "unknown option %s\n", key.c_str());
            return 2;
        }
    }
    struct Case
    {
        std::string spec;
        std::size_t nodes;
        bool prm;
    };
    std::vector<Case> cases{{"gen:rooms2d?rows=3&cols=3&seed=1", 5000, true},
                            {"gen:rooms2d?rows=6&cols=6&seed=1", 5000, true},
                            {"gen:building3d?floors=2&rows=2&cols=2&seed=1", 5000, true},
                            {"gen:building3d?floors=2&rows=2&cols=2&seed=1", 60000, false}};
    for (const char* map : {"movingai_hog2/mapf/room-64-64-16.map", "movingai_hog2/mapf/den312d.map",
                            "movingai_hog2/da2/ht_chantry.map", "movingai_hog2/mapf/maze-128-128-10.map"})
        if (std::filesystem::exists(s.data + "/" + map))
            cases.push_back(
                {s.data + "/" + map, 5000, std::string(map).find("room-64") != std::string::npos});
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& c : cases)
    {
        std::fprintf(stderr, "measuring %s (budget %zu)\n", c.spec.c_str(), c.nodes);
        rows.push_back(measure(c.spec, c.nodes, s, c.prm));
    }
    writeStreamAtomically(s.out + ".json", [&](std::ostream& o) { o << rows.dump(2) << "\n"; });
    const std::string md = markdown(rows, command, s);
    writeStreamAtomically(s.out + ".md", [&](std::ostream& o) { o << md; });
    std::printf("%s", md.c_str());
}
