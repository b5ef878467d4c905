#pragma once

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <memory>
#include <string>

#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/planner/FieldInference.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    /** \brief The H-NTFields planner: paths read from a learned travel-time field by sampling-based MPC,
        by default guided along the sparse sphere roadmap the field was trained with (see FieldInference).
        For RealVectorStateSpace problems whose dimension and bounds match the model (checked in setup()).

        Every motion it takes is checked with the space's motion validator and the final path is
        validated again segment by segment, so EXACT_SOLUTION always means a valid path that satisfies the
        goal; an unfinished query gives the valid prefix that ends nearest the goal as an approximate
        solution. With several starts it plans from all of them in one batch and keeps the shortest path;
        a GoalSampleableRegion goal contributes its first sample.

        Parameters (declareParam, so Benchmark and setParams() see them): \c inference (guided, mpc,
        gradient), \c samples, \c horizon, \c step (0: 1.5% of the longest side), \c noise, \c temperature,
        \c patience, \c max_steps, \c shortcut, \c seed, \c model_path and \c roadmap_path (files loaded in
        setup(); the roadmap needs the space's validity checker to be a SceneValidityChecker). */
    class HNTFields : public ompl::base::Planner
    {
      public:
        /** \brief A planner to be given its model through the \c model_path (and \c roadmap_path)
            parameters. */
        explicit HNTFields(const ompl::base::SpaceInformationPtr& si);
        /** \brief \e roadmap may be null for the pure-field inference modes. */
        HNTFields(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TimeField> field,
                  std::shared_ptr<const SphereRoadmap> roadmap);
        ~HNTFields() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
        void setup() override;
        void clear() override;
        /** \brief The last path's states and edges, with the MPC statistics as properties
            ("mpc steps INTEGER", "fallbacks INTEGER", "rejected rollouts INTEGER"). */
        void getPlannerData(ompl::base::PlannerData& data) const override;

        /** \brief Plans many start-goal pairs at once (one network call per MPC iteration for all of
            them); the planner must be set up. Paths are valid but not re-validated here. */
        std::vector<InferenceResult> planBatch(const std::vector<FieldInference::Query>& queries,
                                               const ompl::base::PlannerTerminationCondition& ptc) const;

        /** \brief Where `ompl-hnt train` writes the roadmap of model \e modelPath (x.hnt -> x.hntr). */
        static std::string roadmapPathFor(const std::string& modelPath);

        const std::shared_ptr<const TimeField>& timeField() const { return field_; }
        const std::shared_ptr<const SphereRoadmap>& roadmap() const { return roadmap_; }
        const InferenceOptions& inferenceOptions() const { return options_; }

        void setInference(const std::string& name);
        std::string getInference() const { return inferenceName(options_.inference); }
        void setSamples(unsigned samples) { options_.samples = samples; }
        unsigned getSamples() const { return static_cast<unsigned>(options_.samples); }
        void setHorizon(unsigned horizon) { options_.horizon = horizon; }
        unsigned getHorizon() const { return static_cast<unsigned>(options_.horizon); }
        void setStep(double step) { options_.step = step; }
        double getStep() const { return options_.step; }
        void setNoise(double noise) { options_.noise = noise; }
        double getNoise() const { return options_.noise; }
        void setTemperature(double temperature) { options_.temperature = temperature; }
        double getTemperature() const { return options_.temperature; }
        void setPatience(unsigned patience) { options_.patience = patience; }
        unsigned getPatience() const { return static_cast<unsigned>(options_.patience); }
        void setMaxSteps(unsigned steps) { options_.maxSteps = steps; }
        unsigned getMaxSteps() const { return static_cast<unsigned>(options_.maxSteps); }
        void setShortcut(bool shortcut) { options_.shortcut = shortcut; }
        bool getShortcut() const { return options_.shortcut; }
        void setSeed(unsigned seed) { options_.seed = seed; }
        unsigned getSeed() const { return static_cast<unsigned>(options_.seed); }
        void setModelPath(const std::string& path);
        const std::string& getModelPath() const { return modelPath_; }
        void setRoadmapPath(const std::string& path);
        const std::string& getRoadmapPath() const { return roadmapPath_; }

      private:
        void declareParams();
        void loadFiles();
        void checkModelMatchesSpace() const;
        bool motionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
        std::shared_ptr<ompl::geometric::PathGeometric> validPrefix(const std::vector<Eigen::VectorXd>& path,
                                                                    bool* complete) const;

        std::shared_ptr<const TimeField> field_;
        std::shared_ptr<const SphereRoadmap> roadmap_;
        InferenceOptions options_;
        std::string modelPath_, roadmapPath_;
        ompl::base::State *from_ = nullptr, *to_ = nullptr;  // scratch states for motion checks
        std::shared_ptr<ompl::geometric::PathGeometric> lastPath_;
        InferenceResult lastResult_;
    };
}  // namespace ompl_hnt
