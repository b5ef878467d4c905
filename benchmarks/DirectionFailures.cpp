// Where a learned field's direction disagrees with FMM's (issue 4's direction agreement): `ompl-hnt eval`'s
// pairs (400 on 40 goals, seed 7), split by where the start lies: in the open (S* = 1) or next to a wall, and
// where FMM's own direction is steady around it or turning (a corner, a door, a ridge between two routes;
// the least cosine between FMM's direction at the start and at 2d points 1 % of the scene away), plus the
// shape of the failures (how far off, turned toward the straight line or away from it, their time error).
// Usage: ompl_hnt_direction_failures [--out PREFIX] LABEL SCENE MODEL [LABEL SCENE MODEL ...]
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/Evaluation.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Statistics.h"

using namespace ompl_hnt;

namespace
{
    struct PairRecord
    {
        double cosine, lineCosine, steadiness, relativeError;
        bool open, far;
    };

    double cosine(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
    {
        return a.dot(b) / std::max(1e-300, a.norm() * b.norm());
    }

    // The least cosine between FMM's direction at q and at q +- r e_i that are free and reached.
    double steadiness(const TimeGrid& truth, const Scene& scene, const Eigen::VectorXd& q, double r)
    {
        const Eigen::VectorXd g = truth.gradient(q);
        double least = 1;
        for (Eigen::Index i = 0; i < q.size(); ++i)
            for (const double sign : {-1.0, 1.0})
            {
                Eigen::VectorXd p = q;
                p[i] += sign * r;
                if (scene.bounds().contains(p) && scene.clearance(p) > 0 && std::isfinite(truth.time(p)))
                    least = std::min(least, cosine(truth.gradient(p), g));
            }
        return least;
    }

    std::vector<PairRecord> records(const std::string& spec, const std::string& model)
    {
        const auto scene = loadScene(spec);
        const SpeedField speed(scene);
        ModelLoadOptions fieldOnly;
        fieldOnly.loadRoadmap = false;
        const auto field = loadModel(scene, model, fieldOnly).field;
        const FastMarching fm(speed, defaultFmmResolution(speed.scene()));
        const double r = 0.01 * speed.scene().bounds().maxExtent();
        std::vector<PairRecord> out;
        // evaluatePredictor draws the pairs; the predictor sees each goal's starts and keeps what it needs.
        evaluatePredictor(
            [&](const Eigen::MatrixXd& starts, const Eigen::VectorXd& goal, Eigen::VectorXd& T,
                Eigen::MatrixXd& grad)
            {
                field->timesAndGradients(starts, goal.replicate(1, starts.cols()), T, &grad, nullptr);
                const TimeGrid truth = *fm.solve(goal);
                for (Eigen::Index k = 0; k < starts.cols(); ++k)
                {
                    const Eigen::VectorXd q = starts.col(k), g = truth.gradient(q), line = q - goal;
                    const double t = truth.time(q);
                    out.push_back({cosine(grad.col(k), g), cosine(grad.col(k), line) - cosine(g, line),
                                   steadiness(truth, speed.scene(), q, r), std::abs(T[k] - t) / t,
                                   speed.speed(q) >= 1.0, t >= 1.5 * line.norm()});
                }
            },
            speed, 400, 40, 7);
        return out;
    }

    nlohmann::json share(const std::vector<PairRecord>& all, bool (*in)(const PairRecord&))
    {
        std::size_t n = 0, agree = 0;
        for (const auto& p : all)
            if (in(p))
            {
                ++n;
                agree += p.cosine > 0.9;
            }
        return {{"pairs", n}, {"direction_agreement", n ? double(agree) / double(n) : 0.0}};
    }

    nlohmann::json summary(const std::string& label, const std::vector<PairRecord>& all)
    {
        std::size_t fails = 0, nearMiss = 0, towardLine = 0;
        std::vector<double> failError, agreeError;
        for (const auto& p : all)
        {
            (p.cosine > 0.9 ? agreeError : failError).push_back(p.relativeError);
            if (p.cosine > 0.9)
                continue;
            ++fails;
            nearMiss += p.cosine >= 0.7;
            towardLine += p.lineCosine > 0;
        }
        auto of = [&](std::size_t k) { return fails ? double(k) / double(fails) : 0.0; };
        return {{"scene", label},
                {"all", share(all, [](const PairRecord&) { return true; })},
                {"open", share(all, [](const PairRecord& p) { return p.open; })},
                {"by_wall", share(all, [](const PairRecord& p) { return !p.open; })},
                {"steady", share(all, [](const PairRecord& p) { return p.steadiness >= 0.95; })},
                {"turning", share(all, [](const PairRecord& p) { return p.steadiness < 0.95; })},
                {"near", share(all, [](const PairRecord& p) { return !p.far; })},
                {"far", share(all, [](const PairRecord& p) { return p.far; })},
                {"failures", fails},
                {"failures_cos_0.7_to_0.9", of(nearMiss)},
                {"failures_toward_straight_line", of(towardLine)},
                {"failures_median_rel_error", median(failError)},
                {"agreeing_median_rel_error", median(agreeError)}};
    }

    std::string markdown(const nlohmann::json& rows, const std::string& command)
    {
        std::ostringstream md;
        md << "# Where the field's direction disagrees with FMM's\n\nCommand: `" << command
           << "`. `ompl-hnt eval`'s pairs (400, 40 goals, seed 7); direction agreement (cos > 0.9 at the "
              "start) "
              "by where the start lies: open (S* = 1) or by a wall (S* < 1); FMM's direction steady around "
              "it "
              "(cosine >= 0.95 with FMM's at 2d points 1 % of the scene away) or turning; near or far pairs. "
              "Failures: the share 0.7 <= cos <= 0.9, the share turned toward the straight line to the goal, "
              "and the median relative time error of failing and of agreeing pairs.\n\n"
              "| scene | all | open | by wall | steady | turning | near | far | failures | cos 0.7-0.9 | "
              "toward line | error failing / agreeing "
              "|\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        auto cell = [](const nlohmann::json& s)
        {
            char text[64];
            std::snprintf(text, sizeof text, "%.1f %% (%d)", 100 * s["direction_agreement"].get<double>(),
                          s["pairs"].get<int>());
            return std::string(text);
        };
        for (const auto& r : rows)
        {
            char tail[160];
            std::snprintf(tail, sizeof tail, "%d | %.0f %% | %.0f %% | %.1f %% / %.1f %% |",
                          r["failures"].get<int>(), 100 * r["failures_cos_0.7_to_0.9"].get<double>(),
                          100 * r["failures_toward_straight_line"].get<double>(),
                          100 * r["failures_median_rel_error"].get<double>(),
                          100 * r["agreeing_median_rel_error"].get<double>());
            md << "| " << r["scene"].get<std::string>();
            for (const char* key : {"all", "open", "by_wall", "steady", "turning", "near", "far"})
                md << " | " << cell(r[key]);
            md << " | " << tail << "\n";
        }
        return md.str();
    }
}  // namespace

int main(int argc, char** argv)
{
    std::string out = "benchmarks/results/field_accuracy/direction_failures",
                command = "ompl_hnt_direction_failures";
    int first = 1;
    if (argc > 2 && std::string(argv[1]) == "--out")
    {
        out = argv[2];
        command += std::string(" --out ") + argv[2];
        first = 3;
    }
    if (argc <= first || (argc - first) % 3 != 0)
    {
        std::fprintf(stderr, "usage: ompl_hnt_direction_failures [--out PREFIX] LABEL SCENE MODEL [...]\n");
        return 2;
    }
    nlohmann::json rows = nlohmann::json::array();
    try
    {
        for (int i = first; i < argc; i += 3)
        {
            std::fprintf(stderr, "measuring %s\n", argv[i]);
            rows.push_back(summary(argv[i], records(argv[i + 1], argv[i + 2])));
            command += std::string(" ") + argv[i] + " '" + argv[i + 1] + "' " + argv[i + 2];
        }
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "ompl_hnt_direction_failures: %s\n", e.what());
        return 1;
    }
    writeStreamAtomically(out + ".json", [&](std::ostream& o) { o << rows.dump(2) << "\n"; });
    writeStreamAtomically(out + ".md", [&](std::ostream& o) { o << markdown(rows, command); });
    std::printf("%s", markdown(rows, command).c_str());
}
