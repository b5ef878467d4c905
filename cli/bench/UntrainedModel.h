#pragma once

#include <filesystem>
#include <string>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt::cli
{
    /** \brief The control for what training adds: a model of the same architecture as \e modelPath's, on the
        same roadmap, trained for a token 100 steps, written with its roadmap into a fresh temporary folder
        (removed with this object). Planners named e.g. HNTFields@untrained plan with it. */
    class UntrainedModel
    {
      public:
        UntrainedModel(const std::shared_ptr<const Scene>& scene, const std::string& modelPath);
        ~UntrainedModel();
        UntrainedModel(const UntrainedModel&) = delete;
        UntrainedModel& operator=(const UntrainedModel&) = delete;

        /** \brief The model file (its roadmap beside it). */
        std::string path() const { return (folder_ / "untrained.hnt").string(); }

        static constexpr std::size_t kSteps = 100;

      private:
        std::filesystem::path folder_;
    };
}  // namespace ompl_hnt::cli
