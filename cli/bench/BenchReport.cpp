#include "BenchReport.h"

#include <cstdio>

#include "PathRecheck.h"
#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/render/Charts.h"
#include "ompl_hnt/render/FieldPictures.h"

namespace ompl_hnt::cli
{
    /** The queries whose FMM path is at least 1.5 times the straight line (none without FMM). */
    std::vector<std::size_t> hardQueries(const std::vector<Query>& queries,
                                         const std::vector<RunOutcome>* fmm)
    {
        std::vector<std::size_t> hard;
        for (std::size_t q = 0; fmm && q < queries.size(); ++q)
            if ((*fmm)[q].success && (*fmm)[q].length >= 1.5 * (queries[q].goal - queries[q].start).norm())
                hard.push_back(q);
        return hard;
    }

    // The paper's Figure 3: every planner's path for one query over the speed field, with a legend.
    void drawQueryPaths(const std::string& png, const std::shared_ptr<const Scene>& scene,
                        const std::vector<std::string>& names, const std::vector<Path>& paths,
                        const Query& query, std::size_t index)
    {
        auto picture = drawSpeedField(SpeedField(scene), scene->dimension() == 3 ? query.goal[2] : 0.0);
        for (std::size_t p = 0; p < names.size(); ++p)
        {
            drawPath(*picture, paths[p], categoricalColour(p), p == 0);
            picture->legend(names[p] + (paths[p].empty() ? ": no path" : ""), categoricalColour(p),
                            static_cast<int>(p));
        }
        picture->title(scene->name() + ": every planner's path for query " + std::to_string(index));
        picture->save(png);
    }

    void printTable(const nlohmann::json& out, const std::vector<std::string>& names)
    {
        std::printf(
            "%s: %zu queries (%zu hard), %g s limit, %s cost, %s motion check; 'collide': successful "
            "paths in collision when checked again (%s, %s)\n\n%-24s %8s %8s "
            "%11s %11s %9s %9s %10s %9s %8s\n",
            out["scene"].get<std::string>().c_str(), out["queries"].get<std::size_t>(),
            out["hard_queries"].get<std::size_t>(), out["time_limit_s"].get<double>(),
            out["objective"].get<std::string>().c_str(), out["motion_check"].get<std::string>().c_str(),
            out["recheck"]["collision"].get<std::string>().c_str(),
            out["recheck"]["motion_check"].get<std::string>().c_str(), "planner", "success", "hard",
            "median [s]", "mean [s]", "length", "vs FMM", "first [s]", "cost/FMM", "collide");
        auto orDash = [](const nlohmann::json& value, const char* format)
        {
            char text[32] = "-";
            if (value.is_number())
                std::snprintf(text, sizeof text, format, value.get<double>());
            return std::string(text);
        };
        for (const auto& name : names)
        {
            const auto& r = out["planners"][name];
            std::printf("%-24s %7.1f%% %7.1f%% %11.4f %11.4f %9.3f %9s %10s %9s %8s\n", name.c_str(),
                        100 * r["success_rate"].get<double>(),
                        r["hard"].is_null() ? 0.0 : 100 * r["hard"]["success_rate"].get<double>(),
                        r["time_median_s"].get<double>(), r["time_mean_s"].get<double>(),
                        r["length_mean"].get<double>(), orDash(r["length_ratio_fmm_mean"], "%.3f").c_str(),
                        orDash(r["first_solution_median_s"], "%.4f").c_str(),
                        orDash(r["cost_ratio_fmm_mean"], "%.3f").c_str(),
                        orDash(r["collisions"], "%.0f").c_str());
        }
    }
}  // namespace ompl_hnt::cli
