#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "ompl_hnt/scene/Scene.h"
#include "ompl_hnt/train/Pipeline.h"

// What --json prints, in the same shapes in every subcommand.
namespace ompl_hnt::cli
{
    /** \brief \e j as indented JSON text; bytes that are not UTF-8 (a path's, say) become U+FFFD instead of
        an exception. */
    std::string jsonText(const nlohmann::json& j);

    /** \brief A point as a JSON array. */
    nlohmann::json toJson(const Eigen::VectorXd& q);

    /** \brief The scene's bounds as [[lo, hi], ...]. */
    nlohmann::json boundsJson(const Scene& scene);

    /** \brief What a training run did, as `train --json` prints it (mode, pairs, epochs, steps, train_time_s,
        step_ms, final_loss, final_terms, stop_reason, rollbacks, roadmap_nodes, parameters, validation, out,
        roadmap). */
    nlohmann::json trainingJson(const TrainedField& trained, const std::string& modelPath);
}  // namespace ompl_hnt::cli
