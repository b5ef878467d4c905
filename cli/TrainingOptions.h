#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "ompl_hnt/train/Pipeline.h"

namespace ompl_hnt::cli
{
    /** \brief What a training is asked to do by name: the pipeline's options, and the choices given as words
        (--mode, --weighting, --output, --eikonal, --td-speed) until resolved() applies them. */
    struct TrainingOptions
    {
        std::string mode = "full", weighting = "mixed", output = "sigmoid", eikonal = "paper",
                    tdSpeed = "start";
        PipelineOptions pipeline;

        /** \brief The pipeline's options with the named choices applied. */
        PipelineOptions resolved() const;
    };

    /** \brief Adds the training's options (losses, pairs, roadmap, network, schedule: everything of train's
        but the files, checkpoints and output format) to \e cmd, writing into \e o: the ompl-hnt train command
        and the Python module's train(**options) read them alike. */
    void addTrainingOptions(CLI::App& cmd, TrainingOptions& o);
}  // namespace ompl_hnt::cli
