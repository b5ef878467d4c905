// How well the ground truth agrees with itself: FMM on a grid of half and of twice the default resolution,
// measured against the default grid exactly as `ompl-hnt eval` measures a learned field (the same 400 pairs
// on 40 goals, seed 7). Its direction agreement is the ceiling that grid error alone puts on a field's.
// Usage: ompl_hnt_fmm_agreement [--out PREFIX] [--data DIR]   (writes PREFIX.json and PREFIX.md)
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/Evaluation.h"
#include "ompl_hnt/util/AtomicFile.h"

using namespace ompl_hnt;

namespace
{
    nlohmann::json accuracy(const FieldAccuracy& a)
    {
        return {{"pairs", a.pairs},
                {"median_rel_error", a.medianRelativeError},
                {"direction_agreement", a.directionAgreement}};
    }

    nlohmann::json measure(const std::string& label, const std::string& spec, double factor)
    {
        const SpeedField speed(loadScene(spec));
        const int resolution = static_cast<int>(factor * defaultFmmResolution(speed.scene()));
        const FastMarching fm(speed, resolution);
        const FieldEvaluation e = evaluatePredictor(fastMarchingPredictor(fm), speed, 400, 40, 7);
        return {{"scene", label},         {"resolution", resolution}, {"factor", factor},
                {"all", accuracy(e.all)}, {"near", accuracy(e.near)}, {"far", accuracy(e.far)}};
    }

    std::string markdown(const nlohmann::json& rows, const std::string& command)
    {
        std::ostringstream md;
        md << "# FMM against itself: the ceiling of direction agreement\n\nCommand: `" << command
           << "`. FMM on another grid measured against the default one, as `ompl-hnt eval` measures a "
              "learned field (400 pairs, 40 goals, seed 7; direction: cos(-grad T, -grad T_FMM) > 0.9 at the "
              "start).\n\n| scene | grid | median err | direction | near direction | far direction |\n"
              "|---|---:|---:|---:|---:|---:|\n";
        for (const auto& r : rows)
        {
            char line[200];
            std::snprintf(line, sizeof line, "| %s | %d (%gx) | %.1f%% | %.1f%% | %.1f%% | %.1f%% |\n",
                          r["scene"].get<std::string>().c_str(), r["resolution"].get<int>(),
                          r["factor"].get<double>(), 100 * r["all"]["median_rel_error"].get<double>(),
                          100 * r["all"]["direction_agreement"].get<double>(),
                          100 * r["near"]["direction_agreement"].get<double>(),
                          100 * r["far"]["direction_agreement"].get<double>());
            md << line;
        }
        return md.str();
    }
}  // namespace

int main(int argc, char** argv)
{
    std::string out = "benchmarks/results/field_accuracy/fmm_agreement",
                data = "../shared/data/movingai_hog2", command = "ompl_hnt_fmm_agreement";
    for (int i = 1; i < argc; i += 2)
    {
        const std::string flag = argv[i];
        if ((flag != "--out" && flag != "--data") || i + 1 == argc)
        {
            std::fprintf(stderr, "usage: ompl_hnt_fmm_agreement [--out PREFIX] [--data DIR]\n");
            return 2;
        }
        (flag == "--out" ? out : data) = argv[i + 1];
        command += " " + flag + " " + argv[i + 1];
    }
    nlohmann::json rows = nlohmann::json::array();
    try
    {
        for (const auto& [label, spec] : std::vector<std::pair<std::string, std::string>>{
                 {"rooms3x3", "gen:rooms2d?rows=3&cols=3&seed=1"},
                 {"room-64-64-16", data + "/mapf/room-64-64-16.map"},
                 {"den312d", data + "/mapf/den312d.map"}})
            for (const double factor : {0.5, 2.0})
            {
                std::fprintf(stderr, "measuring %s at %gx\n", label.c_str(), factor);
                rows.push_back(measure(label, spec, factor));
            }
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "ompl_hnt_fmm_agreement: %s\n", e.what());
        return 1;
    }
    writeStreamAtomically(out + ".json", [&](std::ostream& o) { o << rows.dump(2) << "\n"; });
    writeStreamAtomically(out + ".md", [&](std::ostream& o) { o << markdown(rows, command); });
    std::printf("%s", markdown(rows, command).c_str());
}
