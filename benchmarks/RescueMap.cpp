// Where the roadmap rescues field-first inference (issue 31, item 2): random free queries of one roadmap
// component, planned by FieldInference in field mode on each model, and for every rescue where the two ends
// stood when the field stalled: how much of the query's FMM travel time the field had covered by then, how
// far those points are from the obstacles beside the free space at large, and a picture of them over S*.
// Usage: ompl_hnt_rescue_map [--queries N] [--out PREFIX] SCENE LABEL=MODEL [LABEL=MODEL | untrained ...]
//        (2D and 3D scenes: FMM is the reference; PREFIX.json, PREFIX.md and, for a model with rescues,
//        PREFIX_LABEL.png; `untrained`: bench's control, the first model's roadmap with its network trained
//        for 100 steps)
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "UntrainedModel.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/inference/FieldInference.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/render/FieldPictures.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Statistics.h"

using namespace ompl_hnt;

namespace
{
    /** \e value, or null when it is a statistic of no \e values. */
    nlohmann::json orNull(const std::vector<double>& values, double value)
    {
        return values.empty() ? nlohmann::json() : nlohmann::json(value);
    }

    struct Rescue
    {
        Eigen::VectorXd at, to;  // where the start's end and the goal's end stood
    };

    /** \e count free pairs that \e roadmap joins (one component), seed 11. */
    std::vector<Query> drawQueries(const std::shared_ptr<const Scene>& scene, const SphereRoadmap& roadmap,
                                   int count)
    {
        FreeStateSampler sampler(scene, 11);
        std::vector<Query> out;
        while (static_cast<int>(out.size()) < count)
        {
            Query q{sampler.sample(), sampler.sample()};
            try
            {
                roadmap.route(q.start, q.goal);
                out.push_back(q);
            }
            catch (const ArgumentError&)
            {
                // two components, or an end no node sees: drawn again
            }
        }
        return out;
    }

    std::vector<InferenceResult> planFieldFirst(const LoadedModel& model, const std::vector<Query>& queries)
    {
        const Scene& scene = *model.scene;
        InferenceOptions options;
        options.inference = Inference::Field;
        const FieldInference inference(
            model.field, model.roadmap,
            [&scene](const Eigen::VectorXd& a, const Eigen::VectorXd& b)
            { return scene.isSegmentValid(a, b); },
            options, [&scene](const Eigen::VectorXd& q) { return scene.freeBall(q); });
        return inference.plan(queries, [] { return false; });
    }

    /** The median clearance of 2,000 uniform free states of \e scene (seed 5). */
    double freeClearanceMedian(const std::shared_ptr<const Scene>& scene)
    {
        FreeStateSampler uniform(scene, 5);
        std::vector<double> clearance;
        for (int k = 0; k < 2000; ++k)
            clearance.push_back(scene->clearance(uniform.sample()));
        return median(clearance);
    }

    nlohmann::json summarise(const std::string& label, const LoadedModel& model, const FastMarching& fmm,
                             double freeClearance, const std::vector<Query>& queries,
                             const std::vector<InferenceResult>& results, std::vector<Rescue>& rescues)
    {
        const SpeedField& speed = *model.speed;
        std::size_t reached = 0;
        std::vector<double> carried, clearance;
        for (std::size_t i = 0; i < results.size(); ++i)
        {
            reached += results[i].reached;
            if (!results[i].rescues)
                continue;
            const Eigen::VectorXd& a = results[i].rescuedAt;
            const Eigen::VectorXd& b = results[i].rescuedTo;
            const auto fromGoal = fmm.solve(queries[i].goal), fromB = fmm.solve(b);
            const double whole = fromGoal->time(queries[i].start), left = fromB->time(a);
            const double share = std::isfinite(whole) && std::isfinite(left) && whole > 0
                                     ? std::clamp(1.0 - left / whole, 0.0, 1.0)
                                     : 0.0;
            rescues.push_back({a, b});
            carried.push_back(share);
            for (const Eigen::VectorXd* p : {&a, &b})
                clearance.push_back(speed.scene().clearance(*p));
        }
        return {{"label", label},
                {"queries", queries.size()},
                {"reached", reached},
                {"rescued", rescues.size()},
                {"rescue_rate", double(rescues.size()) / double(queries.size())},
                {"carried_median", orNull(carried, median(carried))},
                {"carried_mean", orNull(carried, mean(carried))},
                {"rescue_clearance_median", orNull(clearance, median(clearance))},
                {"free_clearance_median", freeClearance}};
    }

    void drawRescues(const SpeedField& speed, const std::vector<Rescue>& rescues, const std::string& title,
                     const std::string& path)
    {
        const auto picture = drawSpeedField(speed);
        const Colour start{0.9, 0.1, 0.1}, goal{1.0, 0.6, 0.0};
        for (const Rescue& r : rescues)
        {
            picture->dot(r.at.head<2>(), start, 4.0);
            picture->dot(r.to.head<2>(), goal, 4.0);
        }
        picture->title(title);
        picture->legend("start's end", start, 0);
        picture->legend("goal's end", goal, 1);
        picture->save(path);
    }

    std::string markdown(const nlohmann::json& rows, const std::string& command)
    {
        std::ostringstream md;
        md << "# Where the roadmap rescues field-first inference\n\nCommand: `" << command
           << "`. Random free queries of one roadmap component (seed 11), field-first inference (defaults), "
              "per model: the queries the roadmap finished; of those, the share of the query's FMM travel "
              "time "
              "the two ends had covered when the field stalled (1 - T(start's end, goal's end) / T(start, "
              "goal)); the median clearance of those ends beside that of 2,000 uniform free states.\n\n"
              "| model | queries | reached | rescued | carried before the rescue (median, mean) | "
              "clearance at the ends / free |\n|---|---:|---:|---:|---:|---:|\n";
        auto percent = [](const nlohmann::json& v) {
            return v.is_null() ? std::string("–") : std::to_string(std::lround(100 * v.get<double>())) + " %";
        };
        auto length = [](const nlohmann::json& v)
        {
            char text[32] = "–";
            if (!v.is_null())
                std::snprintf(text, sizeof text, "%.3g", v.get<double>());
            return std::string(text);
        };
        for (const auto& r : rows)
            md << "| " << r["label"].get<std::string>() << " | " << r["queries"].get<int>() << " | "
               << r["reached"].get<int>() << " | " << percent(r["rescue_rate"]) << " | "
               << percent(r["carried_median"]) << ", " << percent(r["carried_mean"]) << " | "
               << length(r["rescue_clearance_median"]) << " / " << length(r["free_clearance_median"])
               << " |\n";
        return md.str();
    }
}  // namespace

int main(int argc, char** argv)
{
    std::string out = "benchmarks/results/field_first/rescue_map";
    int queries = 100, first = 1;
    for (; first + 1 < argc && argv[first][0] == '-'; first += 2)
        if (std::string(argv[first]) == "--out")
            out = argv[first + 1];
        else if (std::string(argv[first]) == "--queries")
            queries = std::atoi(argv[first + 1]);
        else
            first = argc;  // an unknown option: the usage below
    if (argc - first < 2 || queries < 1)
    {
        std::fprintf(stderr,
                     "usage: ompl_hnt_rescue_map [--queries N] [--out PREFIX] SCENE LABEL=MODEL [...]\n");
        return 2;
    }
    std::string command = "ompl_hnt_rescue_map --queries " + std::to_string(queries) + " --out " + out;
    nlohmann::json rows = nlohmann::json::array();
    try
    {
        const auto scene = loadScene(argv[first]);
        command += std::string(" '") + argv[first] + "'";
        const double freeClearance = freeClearanceMedian(scene);
        std::vector<Query> drawn;
        std::string firstModel;
        for (int i = first + 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            const auto eq = arg.find('=');
            if (eq == std::string::npos && (arg != "untrained" || firstModel.empty()))
                throw ArgumentError("expected LABEL=MODEL (or untrained after one), not '" + arg + "'");
            const std::string label = eq == std::string::npos ? arg : arg.substr(0, eq);
            std::unique_ptr<cli::UntrainedModel> control;
            if (eq == std::string::npos)
                control = std::make_unique<cli::UntrainedModel>(scene, firstModel);
            const std::string path = control ? control->path() : arg.substr(eq + 1);
            if (firstModel.empty())
                firstModel = path;
            const LoadedModel model = loadModel(scene, path);
            if (drawn.empty())
                drawn = drawQueries(scene, *model.roadmap, queries);
            std::fprintf(stderr, "planning %d queries on %s\n", queries, label.c_str());
            const FastMarching fmm(*model.speed, defaultFmmResolution(*scene));
            std::vector<Rescue> rescues;
            rows.push_back(
                summarise(label, model, fmm, freeClearance, drawn, planFieldFirst(model, drawn), rescues));
            if (!rescues.empty())  // nothing to show where nothing stalled
                drawRescues(*model.speed, rescues,
                            "Where field-first stalled, " + label + ": " + std::to_string(rescues.size()) +
                                " of " + std::to_string(queries) + " queries rescued",
                            out + "_" + label + ".png");
            command += " " + arg;
        }
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "ompl_hnt_rescue_map: %s\n", e.what());
        return 1;
    }
    writeStreamAtomically(out + ".json", [&](std::ostream& o) { o << rows.dump(2) << "\n"; });
    writeStreamAtomically(out + ".md", [&](std::ostream& o) { o << markdown(rows, command); });
    std::printf("%s", markdown(rows, command).c_str());
}
