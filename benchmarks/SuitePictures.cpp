// The suite's charts from its results: a bar chart of success rates (results.json) and box plots of the
// per-run planning times read back from the OMPL Benchmark logs (SCENE.log), pooled over the suite and per
// scene. Usage: ompl_hnt_suite_pictures RESULTS_DIR OUT_PREFIX
//   e.g. build/benchmarks/ompl_hnt_suite_pictures benchmarks/results/suite benchmarks/results/suite/suite
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/render/Charts.h"

namespace
{
    using namespace ompl_hnt;

    // One planner's runs in an OMPL Benchmark log: property names and, per run, the values ("" if unset).
    struct PlannerRuns
    {
        std::string name;
        std::vector<std::string> properties;
        std::vector<std::vector<std::string>> runs;

        double value(std::size_t run, const std::string& property) const
        {
            for (std::size_t i = 0; i < properties.size(); ++i)
                if (properties[i] == property && i < runs[run].size() && !runs[run][i].empty())
                    return std::stod(runs[run][i]);
            return 0.0;
        }
    };

    std::vector<std::string> split(const std::string& line)
    {
        std::vector<std::string> items;
        std::stringstream in(line);
        std::string item;
        while (std::getline(in, item, ';'))
            items.push_back(std::regex_replace(item, std::regex("^ +| +$"), ""));
        return items;
    }

    std::size_t countLine(std::istream& in, const std::string& what, const std::string& path)
    {
        std::string line;
        std::smatch m;
        if (!std::getline(in, line) || !std::regex_match(line, m, std::regex("(\\d+) " + what)))
            throw FileError(path, "expected '<n> " + what + "', got '" + line + "'");
        return std::stoul(m[1]);
    }

    std::vector<PlannerRuns> readBenchmarkLog(const std::string& path)
    {
        std::ifstream in(path);
        if (!in)
            throw FileError(path, "cannot open benchmark log");
        std::string line;
        std::smatch m;
        while (std::getline(in, line) && !std::regex_match(line, m, std::regex("(\\d+) planners")))
        {
        }
        if (m.empty())
            throw FileError(path, "no '<n> planners' line: not an OMPL benchmark log");
        std::vector<PlannerRuns> planners(std::stoul(m[1]));
        for (auto& p : planners)
        {
            std::getline(in, p.name);
            if (p.name.rfind("geometric_", 0) == 0)  // OMPL prefixes the planner's type
                p.name = p.name.substr(10);
            for (std::size_t i = countLine(in, "common properties", path); i > 0; --i)
                std::getline(in, line);
            p.properties.resize(countLine(in, "properties for each run", path));
            for (auto& name : p.properties)
                std::getline(in, name);
            p.runs.resize(countLine(in, "runs", path));
            for (auto& run : p.runs)
                std::getline(in, line), run = split(line);
            while (std::getline(in, line) && line != ".")
            {
            }
        }
        return planners;
    }

    // Planning time as the bench command counts it: sampling planners include OMPL's simplification.
    double runTime(const PlannerRuns& p, std::size_t run)
    {
        const bool ours = p.name.rfind("HNTFields", 0) == 0 || p.name == "FMM";
        return p.value(run, "time REAL") + (ours ? 0.0 : p.value(run, "simplification time REAL"));
    }
}  // namespace

int main(int argc, char** argv)
try
{
    if (argc != 3)
    {
        std::cerr << "usage: ompl_hnt_suite_pictures RESULTS_DIR OUT_PREFIX\n";
        return 2;
    }
    const std::string dir = argv[1], prefix = argv[2];
    std::ifstream resultsFile(dir + "/results.json");
    if (!resultsFile)
        throw FileError(dir + "/results.json", "cannot open");
    const nlohmann::json results = nlohmann::json::parse(resultsFile);
    std::vector<std::string> scenes, planners;
    for (const auto& [scene, r] : results.items())
    {
        scenes.push_back(scene);
        for (const auto& [name, p] : r["planners"].items())
            if (std::find(planners.begin(), planners.end(), name) == planners.end())
                planners.push_back(name);
    }
    std::vector<std::vector<double>> success(scenes.size(), std::vector<double>(planners.size(), NAN));
    for (std::size_t s = 0; s < scenes.size(); ++s)
        for (std::size_t k = 0; k < planners.size(); ++k)
            if (results[scenes[s]]["planners"].contains(planners[k]))
                success[s][k] =
                    100 * results[scenes[s]]["planners"][planners[k]]["success_rate"].get<double>();
    saveBarChart(prefix + "_success.png", "Success rate per scene (exact, valid, within the limit)", scenes,
                 planners, success, "success [%]", 100);

    std::map<std::string, std::vector<double>> pooled;
    for (const auto& scene : scenes)
    {
        std::vector<std::vector<double>> times;
        std::vector<std::string> names;
        for (const auto& p : readBenchmarkLog(dir + "/" + scene + ".log"))
        {
            names.push_back(p.name);
            times.emplace_back();
            for (std::size_t r = 0; r < p.runs.size(); ++r)
                times.back().push_back(runTime(p, r));
            auto& all = pooled[p.name];
            all.insert(all.end(), times.back().begin(), times.back().end());
        }
        saveBoxPlot(prefix + "_times_" + scene + ".png", scene + ": planning time per query (all runs)",
                    names, times, "time [s]");
    }
    std::vector<std::vector<double>> times;
    for (const auto& name : planners)
        times.push_back(pooled[name]);
    saveBoxPlot(prefix + "_times.png", "Planning time per query over the suite (all runs)", planners, times,
                "time [s]");
    std::cout << "wrote " << prefix << "_success.png, " << prefix
              << "_times.png and one box plot per scene\n";
    return 0;
}
catch (const ompl_hnt::Error& e)
{
    std::cerr << "ompl_hnt_suite_pictures: error: " << e.what() << "\n";
    return 2;
}
