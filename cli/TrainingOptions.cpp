#include "TrainingOptions.h"

#include <tuple>

#include "CommonOptions.h"
#include "NumberChecks.h"

namespace ompl_hnt::cli
{
    PipelineOptions TrainingOptions::resolved() const
    {
        PipelineOptions p = pipeline;
        p.trainer.mode = parseTrainingMode(mode);
        p.pairs.weighting = weighting == "volume"  ? NodeWeighting::Volume
                            : weighting == "mixed" ? NodeWeighting::Mixed
                                                   : NodeWeighting::Uniform;
        p.architecture.output =
            output == "exp" ? nn::OutputForm::Exponential : nn::OutputForm::InverseSigmoid;
        p.trainer.weights.symmetricEikonal = eikonal == "symmetric";
        p.trainer.weights.linearTdSpeed = tdSpeed == "linear";
        return p;
    }

    void addTrainingOptions(CLI::App& cmd, TrainingOptions& o)
    {
        cmd.add_option("--mode", o.mode, "Losses: full, pde, roadmap or eikonal")->capture_default_str();
        cmd.add_option("--pairs", o.pipeline.pairs.pairs, "Training pairs")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000000));
        cmd.add_option("--weighting", o.weighting,
                       "Roadmap nodes for pairs: uniform, volume (by sphere volume) or mixed (half of each)")
            ->capture_default_str()
            ->check(CLI::IsMember({"uniform", "volume", "mixed"}));
        cmd.add_option("--free-share", o.pipeline.pairs.freeShare,
                       "Share of pairs with both ends uniform in free space (bounds by joining the roadmap)")
            ->capture_default_str()
            ->check(CLI::Range(0.0, 1.0));
        cmd.add_option("--output", o.output, "Output form: exp (T = D e^y) or sigmoid (T = D / sigmoid(y))")
            ->capture_default_str()
            ->check(CLI::IsMember({"exp", "sigmoid"}));
        cmd.add_option("--nodes", o.pipeline.roadmap.maxNodes, "Roadmap node budget")
            ->capture_default_str()
            ->check(CLI::Range(1, 10000000));
        addRoadmapGrowthOptions(cmd, o.pipeline.roadmap);
        cmd.add_option("--epochs", o.pipeline.trainer.epochs, "Passes over the pairs")
            ->capture_default_str()
            ->check(CLI::Range(1, 1000000));
        cmd.add_option("--batch", o.pipeline.trainer.batch, "Mini-batch size")
            ->capture_default_str()
            ->check(CLI::Range(1, 1000000));
        cmd.add_option("--lr", o.pipeline.trainer.learningRate, "AdamW learning rate")->capture_default_str();
        cmd.add_option("--lr-end", o.pipeline.trainer.finalRateShare,
                       "Share of --lr where the cosine schedule ends, in (0, 1]")
            ->capture_default_str();
        cmd.add_option("--average", o.pipeline.trainer.weightAverage,
                       "Decay of a moving average of the weights that the model keeps, in [0, 1) (0: the "
                       "last step's)")
            ->capture_default_str();
        cmd.add_option("--time-budget", o.pipeline.trainer.timeBudget,
                       "Stop after this many seconds (0: none)")
            ->capture_default_str();
        cmd.add_option("--threads", o.pipeline.trainer.threads, "Threads (0: all)")
            ->check(CLI::Range(0, 1024))
            ->capture_default_str();
        cmd.add_option("--seed", o.pipeline.trainer.seed, "Seed of roadmap, pairs, weights and batches")
            ->capture_default_str();
        cmd.add_option("--width", o.pipeline.architecture.frequencies,
                       "Fourier frequencies (network width / 2)")
            ->capture_default_str();
        cmd.add_option("--blocks", o.pipeline.architecture.blocks, "Gated residual blocks")
            ->capture_default_str();
        cmd.add_option("--sigma", o.pipeline.architecture.fourierSigma, "Std-dev of the Fourier frequencies")
            ->capture_default_str();
        cmd.add_option("--sigma-low", o.pipeline.architecture.fourierSigmaLow,
                       "Draw every second Fourier frequency with this std-dev (0: one scale)")
            ->capture_default_str();
        LossWeights& w = o.pipeline.trainer.weights;
        for (const auto& [name, weight, what] :
             {std::tuple{"--lambda-eikonal", &w.eikonal, "the Eikonal loss"},
              std::tuple{"--lambda-td", &w.td, "the temporal-difference loss"},
              std::tuple{"--lambda-normal", &w.normal, "the normal-alignment loss"},
              std::tuple{"--lambda-roadmap", &w.roadmap, "the roadmap-bounds loss"},
              std::tuple{"--lambda-causality", &w.causality, "T in the causality weight exp(-lambda T)"}})
            cmd.add_option(name, *weight, std::string("Weight of ") + what)
                ->capture_default_str()
                ->check(CLI::Range(0.0, 1e6));
        cmd.add_option("--td-step", w.tdStep,
                       "Step of the temporal-difference target down -grad T, in normalised units (at most "
                       "half the pair's distance)")
            ->capture_default_str()
            ->check(positive());
        cmd.add_option("--td-speed", o.tdSpeed,
                       "Speed over the TD step: start (its length over S* at its start) or linear (S* taken "
                       "linear along the step, integrated exactly)")
            ->capture_default_str()
            ->check(CLI::IsMember({"start", "linear"}));
        cmd.add_option("--lower-stretch", o.pipeline.pairs.lowerStretch,
                       "Divide roadmap graph times by this in the lower bounds (graph routes run longer "
                       "than geodesics; 1: the paper's bound)")
            ->capture_default_str()
            ->check(CLI::Range(1.0, 1e6));
        cmd.add_option("--eikonal", o.eikonal,
                       "Eikonal loss of x = S* |grad T|: paper ((sqrt x - 1)^2) or symmetric (sqrt x + "
                       "1 / sqrt x - 2: a too flat field costs as much as a too steep one)")
            ->capture_default_str()
            ->check(CLI::IsMember({"paper", "symmetric"}));
        cmd.add_option("--bounds-first", o.pipeline.trainer.boundsFirst,
                       "Share of the epochs spent on the roadmap bounds alone before the chosen losses")
            ->capture_default_str();
        cmd.add_option("--prior-epochs", o.pipeline.priorEpochs,
                       "Train a roadmap-bounds field for this many epochs first, then the chosen losses as "
                       "a residual on it (T = T_prior e^y; 0: no prior)")
            ->capture_default_str();
        cmd.add_option("--prior-sigma", o.pipeline.priorSigma,
                       "Std-dev of the prior's Fourier frequencies (0: --sigma's)")
            ->capture_default_str()
            ->check(nonNegative())
            ->needs("--prior-epochs");
        cmd.add_option("--validate-every", o.pipeline.validateEvery,
                       "Check the field against FMM every K epochs (0: never; 200 pairs, 10 FMM solves)")
            ->capture_default_str();
        cmd.add_option("--repair-share", o.pipeline.repairEpochShare,
                       "A repair (train --from): the share of --epochs the old network is fine-tuned for")
            ->capture_default_str()
            ->check(CLI::Range(1e-6, 1.0));
        cmd.add_option("--repair-focus", o.pipeline.repairFocusShare,
                       "A repair (train --from): the share of the pairs' start nodes drawn where the edit is")
            ->capture_default_str()
            ->check(CLI::Range(0.0, 1.0));
    }
}  // namespace ompl_hnt::cli
