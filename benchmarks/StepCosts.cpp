// Where a training step's time goes, side by side in one process: the real trainer's step time on real
// pairs, the step's matrix-product work counted from the architecture, and Eigen's own product rate at the
// network's shapes on one core. Their ratio says how far the step is from the floor that its products set.
// Usage: ompl_hnt_step_costs [--out PREFIX]   (writes PREFIX.json and PREFIX.md)
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/Pipeline.h"
#include "ompl_hnt/util/AtomicFile.h"

using namespace ompl_hnt;

namespace
{
    /** Floating-point operations of the matrix products in one full-mode step (forward with tangents, the two
        TD passes, backward), as TimeNetwork and evaluateLoss issue them. A product of an r x k matrix with a
        k x n one costs 2 r k n. */
    double stepProductFlops(const nn::Architecture& a, double batch)
    {
        const double W = a.width(), H = a.headWidth, L = a.blocks, d = a.dimension;
        const double layer = 2 * W * W * batch;            // one encoder layer on one stream of the batch
        const double ends = 1 + d;                         // value + d tangents per endpoint
        const double encoder = 2 * (2 + L) * ends * layer  // U, V and the blocks, both ends
                               + 2 * (2 + L) * layer       // TD: the moved end, values only, twice
                               + 2 * (2 * L + 1) * ends * layer;  // backward: all dW, dIn of blocks 1..L-1
        const double head = 2 * H * 2 * W * batch;                // first head layer on one stream
        const double heads = (1 + 2 * d) * head * 3               // forward, its dW and dIn (2d tangents)
                             + 2 * head;                          // the two TD passes
        return encoder + heads;
    }

    /** Eigen's single-core rate [GFLOP/s] for the encoder's two product shapes: W x W times W x n (forward,
        input adjoints) and W x n times n x W (weight gradients). */
    double productRate(Eigen::Index W, Eigen::Index n)
    {
        omp_set_num_threads(1);
        const Eigen::MatrixXf A = Eigen::MatrixXf::Random(W, W), X = Eigen::MatrixXf::Random(W, n);
        Eigen::MatrixXf Y(W, n), G(W, W);
        const int repeats = 30;
        Y.noalias() = A * X;  // warm the buffers
        const auto start = std::chrono::steady_clock::now();
        for (int r = 0; r < repeats; ++r)
        {
            Y.noalias() = A * X;
            G.noalias() = Y * X.transpose();
        }
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        omp_set_num_threads(omp_get_num_procs());
        return 2.0 * 2.0 * static_cast<double>(W * W * n) * repeats / s / 1e9;
    }

    nlohmann::json measure(const std::string& spec, std::uint32_t blocks)
    {
        PipelineOptions options;
        options.pairs.pairs = 20000;
        options.trainer.epochs = 10;  // 100 steps of 2,000
        options.architecture.blocks = blocks;
        const TrainedField trained = trainTimeField(loadScene(spec), options);
        const nn::Architecture& a = trained.model.architecture;
        const int threads = omp_get_max_threads();
        const double batch = static_cast<double>(options.trainer.batch);
        const double flops = stepProductFlops(a, batch);
        // Each thread multiplies its share of the batch through all streams at once.
        const double rate =
            productRate(a.width(), static_cast<Eigen::Index>((1 + a.dimension) * batch / threads));
        const double floorMs = 1e3 * flops / (threads * rate * 1e9);
        const double stepMs = trained.report.stepMilliseconds;
        return {{"scene", spec},
                {"dimension", a.dimension},
                {"width", a.width()},
                {"blocks", a.blocks},
                {"batch", options.trainer.batch},
                {"threads", threads},
                {"step_ms", stepMs},
                {"product_gflop_per_step", flops / 1e9},
                {"product_rate_gflops_per_core", rate},
                {"product_floor_ms", floorMs},
                {"floor_share", floorMs / stepMs},
                {"rate_for_25ms_gflops_per_core", flops / 25e-3 / threads / 1e9}};
    }

    std::string markdown(const nlohmann::json& rows, const std::string& command)
    {
        std::ostringstream md;
        md << "# Training step costs\n\nCommand: `" << command
           << "`. A full-mode step on 20,000 real pairs of the scene (the trainer's mean over 100 steps); "
              "the matrix products it issues, counted from the architecture; Eigen's single-core rate for "
              "the encoder's product shapes, measured in the same process; floor = products / (threads x "
              "rate).\n\n"
           << "| scene | d | width | blocks | batch | threads | step [ms] | products [GFLOP] | Eigen rate "
              "[GFLOP/s/core] | product floor [ms] | floor / step | rate for 25 ms [GFLOP/s/core] |\n"
           << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
        md.precision(3);
        for (const auto& r : rows)
            md << "| " << r["scene"].get<std::string>() << " | " << r["dimension"] << " | " << r["width"]
               << " | " << r["blocks"] << " | " << r["batch"] << " | " << r["threads"] << " | "
               << r["step_ms"].get<double>() << " | " << r["product_gflop_per_step"].get<double>() << " | "
               << r["product_rate_gflops_per_core"].get<double>() << " | "
               << r["product_floor_ms"].get<double>() << " | " << r["floor_share"].get<double>() << " | "
               << r["rate_for_25ms_gflops_per_core"].get<double>() << " |\n";
        return md.str();
    }
}  // namespace

int main(int argc, char** argv)
{
    std::string out = "benchmarks/results/step_costs/step_costs", command = "ompl_hnt_step_costs";
    for (int i = 1; i < argc; i += 2)
    {
        if (std::string(argv[i]) != "--out" || i + 1 == argc)
        {
            std::fprintf(stderr, "usage: ompl_hnt_step_costs [--out PREFIX]\n");
            return 2;
        }
        out = argv[i + 1];
        command += std::string(" --out ") + out;
    }
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [spec, blocks] : std::vector<std::pair<std::string, std::uint32_t>>{
             {"gen:rooms2d?rows=3&cols=3&seed=1", 1},
             {"gen:rooms2d?rows=3&cols=3&seed=1", 3},
             {"gen:building3d?floors=2&rows=2&cols=2&seed=1", 1},
             {"gen:building3d?floors=2&rows=2&cols=2&seed=1", 3}})
    {
        std::fprintf(stderr, "measuring %s, %u blocks\n", spec.c_str(), blocks);
        rows.push_back(measure(spec, blocks));
    }
    writeStreamAtomically(out + ".json", [&](std::ostream& o) { o << rows.dump(2) << "\n"; });
    writeStreamAtomically(out + ".md", [&](std::ostream& o) { o << markdown(rows, command); });
    std::printf("%s", markdown(rows, command).c_str());
}
