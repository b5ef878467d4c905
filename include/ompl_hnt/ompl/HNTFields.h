#pragma once

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <memory>
#include <string>

#include "ompl_hnt/inference/FieldInference.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    /** \brief The H-NTFields planner: paths read from a learned travel-time field T(q_start, q_goal) by
        sampling-based MPC, by default guided along the sparse sphere roadmap the field was trained with
        (see FieldInference for the inference modes).

        @par Associated publication:
        R. Ni, Y. Liu and A. H. Qureshi, "Weakly-supervised Learning for Physics-informed Neural Motion
        Planning via Sparse Roadmap" (H-NTFields: Hierarchical Neural Time Fields), Purdue University,
        preprint.

        For state spaces of real coordinates (a RealVectorStateSpace, or a CompoundStateSpace of them as
        MoveIt's joint-group spaces are) whose dimension and bounds match the model's; setup() checks the
        space before it loads any file, then that the model was trained on this scene (its fingerprint,
        where the validity checker is a SceneValidityChecker). setup() does not throw: a missing or
        incompatible model is logged (OMPL_ERROR), setupError() says why, and every solve() then returns
        PlannerStatus::ABORT, so one bad planner does not stop an ompl::tools::Benchmark.

        Every motion it takes is checked with the space's motion validator and the final path is
        validated again segment by segment, so EXACT_SOLUTION always means a valid path that satisfies the
        goal; an unfinished query gives the valid prefix that ends nearest the goal as an approximate
        solution. Goals must be sampleable regions (GoalState, GoalStates, ...): it plans from every start
        toward every goal state available (up to \c kMaxQueries pairs) in one batch and keeps the cheapest
        path.

        With an optimization objective on the problem whose costs add up along a path, the lower the better
        (TravelTimeObjective, any StateCostIntegralObjective), shortcuts are taken only where they do not
       raise its cost, a reached path is then relaxed in it (an elastic band: its states move where that
       lowers the cost, \c relax_sweeps passes at most, within the time left), and the cheapest path in it is
       kept. Under an objective that combines costs otherwise (maximin clearance, minimax) it plans as for
       length.

        Parameters (declareParam, so Benchmark and setParams() see them): \c inference (guided, field, mpc,
        gradient), \c samples, \c horizon, \c step (0: 1.5% of the longest side), \c noise, \c temperature,
        \c patience, \c rescue_patience, \c max_steps, \c shortcut, \c relax_sweeps, \c seed, \c model_path
       and \c roadmap_path (files loaded in setup(); the roadmap needs the space's validity checker to be a
       SceneValidityChecker), and \c allow_other_scene. */
    class HNTFields : public ompl::base::Planner
    {
      public:
        /** \brief Most start-goal pairs one solve() plans in its batch. */
        static constexpr std::size_t kMaxQueries = 256;

        /** \brief A planner to be given its model through the \c model_path (and \c roadmap_path)
            parameters. */
        explicit HNTFields(const ompl::base::SpaceInformationPtr& si);
        /** \brief A planner with a loaded field and roadmap; \e roadmap may be null for the pure-field
            inference modes. */
        HNTFields(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TimeField> field,
                  std::shared_ptr<const SphereRoadmap> roadmap);
        ~HNTFields() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
        /** \brief Checks the space, loads the model files and checks they fit; logs what is wrong instead of
            throwing (see setupError()). */
        void setup() override;
        void clear() override;
        /** \brief The last path's states and edges, with the MPC statistics as properties
            ("mpc steps INTEGER", "fallbacks INTEGER", "rescues INTEGER", "rejected rollouts INTEGER"). */
        void getPlannerData(ompl::base::PlannerData& data) const override;

        /** \brief Why the last setup() failed, or empty when it succeeded. */
        const std::string& setupError() const { return setupError_; }
        /** \brief Rethrows what made the last setup() fail (FileError, ArgumentError, ...); nothing if it
            succeeded. For programs that prefer exceptions to statuses. */
        void rethrowSetupError() const;

        /** \brief Plans many start-goal pairs at once (one network call per MPC iteration for all of
            them), in the model's coordinates; the planner must be set up. Paths are valid but not
            re-validated here. Throws ArgumentError when the planner is not set up or setup() failed. */
        std::vector<InferenceResult> planBatch(const std::vector<FieldInference::Query>& queries,
                                               const ompl::base::PlannerTerminationCondition& ptc) const;

        /** \brief The time field (null before setup() when given by \c model_path). */
        const std::shared_ptr<const TimeField>& timeField() const { return field_; }
        /** \brief The roadmap that guides the inference (null when none is needed or loaded yet). */
        const std::shared_ptr<const SphereRoadmap>& roadmap() const { return roadmap_; }
        /** \brief All inference knobs at once. */
        const InferenceOptions& inferenceOptions() const { return options_; }

        /** \brief Sets the inference mode: "guided", "field", "mpc" or "gradient" (throws ArgumentError
            otherwise). */
        void setInference(const std::string& name);
        /** \brief The inference mode's name. */
        std::string getInference() const { return inferenceName(options_.inference); }
        /** \brief Sets K, the action sequences sampled per MPC step. */
        void setSamples(unsigned samples) { options_.samples = samples; }
        /** \brief K, the action sequences sampled per MPC step. */
        unsigned getSamples() const { return static_cast<unsigned>(options_.samples); }
        /** \brief Sets H, the actions per sampled sequence. */
        void setHorizon(unsigned horizon) { options_.horizon = horizon; }
        /** \brief H, the actions per sampled sequence. */
        unsigned getHorizon() const { return static_cast<unsigned>(options_.horizon); }
        /** \brief Sets the longest action in world units (0: 1.5% of the longest side of the bounds). */
        void setStep(double step) { options_.step = step; }
        /** \brief The longest action in world units (0: 1.5% of the longest side of the bounds). */
        double getStep() const { return options_.step; }
        /** \brief Sets the standard deviation of the action noise, in units of the step. */
        void setNoise(double noise) { options_.noise = noise; }
        /** \brief The standard deviation of the action noise, in units of the step. */
        double getNoise() const { return options_.noise; }
        /** \brief Sets the softmax temperature that weighs the rollouts, in units of the step. */
        void setTemperature(double temperature) { options_.temperature = temperature; }
        /** \brief The softmax temperature that weighs the rollouts, in units of the step. */
        double getTemperature() const { return options_.temperature; }
        /** \brief Sets the MPC steps without a better T before guided inference falls back to its subgoal. */
        void setPatience(unsigned patience) { options_.patience = patience; }
        /** \brief The MPC steps without a better T before guided inference falls back to its subgoal. */
        unsigned getPatience() const { return static_cast<unsigned>(options_.patience); }
        /** \brief Sets the steps without a better T at both ends before field inference calls the roadmap. */
        void setRescuePatience(unsigned steps) { options_.rescuePatience = steps; }
        /** \brief The steps without a better T at both ends before field inference calls the roadmap. */
        unsigned getRescuePatience() const { return static_cast<unsigned>(options_.rescuePatience); }
        /** \brief Sets the most MPC (or gradient) steps per query and front. */
        void setMaxSteps(unsigned steps) { options_.maxSteps = steps; }
        /** \brief The most MPC (or gradient) steps per query and front. */
        unsigned getMaxSteps() const { return static_cast<unsigned>(options_.maxSteps); }
        /** \brief Whether the final path is shortcut greedily along straight valid motions. */
        void setShortcut(bool shortcut) { options_.shortcut = shortcut; }
        /** \brief Whether the final path is shortcut greedily along straight valid motions. */
        bool getShortcut() const { return options_.shortcut; }
        /** \brief Sets the passes of the elastic band that lowers a path's cost under an objective other than
            length (0: off). */
        void setRelaxSweeps(unsigned sweeps) { options_.relaxSweeps = sweeps; }
        /** \brief The passes of the elastic band under an objective other than length (0: off). */
        unsigned getRelaxSweeps() const { return static_cast<unsigned>(options_.relaxSweeps); }
        /** \brief Sets the seed of the MPC's action noise (the same seed, the same paths). */
        void setSeed(unsigned seed) { options_.seed = seed; }
        /** \brief The seed of the MPC's action noise. */
        unsigned getSeed() const { return static_cast<unsigned>(options_.seed); }
        /** \brief Sets the model file (.hnt) that setup() loads; its roadmap is beside it unless
            \c roadmap_path says otherwise. Drops a field given before. */
        void setModelPath(const std::string& path);
        /** \brief The model file setup() loads (empty: the field came from the constructor). */
        const std::string& getModelPath() const { return modelPath_; }
        /** \brief Sets the roadmap file (.hntr) that setup() loads for guided inference. */
        void setRoadmapPath(const std::string& path);
        /** \brief The roadmap file setup() loads (empty: beside the model file). */
        const std::string& getRoadmapPath() const { return roadmapPath_; }
        /** \brief Accept a model whose scene fingerprint differs from the scene's (logged as a warning):
            for a scene edited after training, knowing that plans may then fail re-validation. */
        void setAllowOtherScene(bool allow);
        /** \brief Whether a model of another scene is accepted. */
        bool getAllowOtherScene() const { return allowOtherScene_; }

      private:
        void declareParams();
        void configure();
        void loadField();
        void loadRoadmap();
        void checkModelMatchesSpace() const;
        const Scene* scene() const;
        bool motionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
        /** The problem objective's cost of the motion a -> b (null without an objective). */
        FieldInference::MotionCost motionCost() const;
        double pathCost(const std::vector<Eigen::VectorXd>& path) const;

        std::vector<FieldInference::Query> queriesOfProblem(
            const ompl::base::PlannerTerminationCondition& ptc, ompl::base::PlannerStatus* status);
        std::shared_ptr<ompl::geometric::PathGeometric> validPrefix(const std::vector<Eigen::VectorXd>& path,
                                                                    bool* complete) const;

        std::shared_ptr<const TimeField> field_;
        std::shared_ptr<const SphereRoadmap> roadmap_;
        InferenceOptions options_;
        std::string modelPath_, roadmapPath_;
        bool allowOtherScene_ = false;
        std::string setupError_;
        std::exception_ptr setupFailure_;
        ompl::base::State *from_ = nullptr, *to_ = nullptr;  // scratch states for motion checks
        std::shared_ptr<ompl::geometric::PathGeometric> lastPath_;
        InferenceResult lastResult_;
    };

    /** \brief A PlannerAllocator for HNTFields with model file \e modelPath (and \e roadmapPath, empty:
        beside the model), for code that configures planners by name (SimpleSetup::setPlannerAllocator,
        MoveIt-style planner configurations). */
    ompl::base::PlannerAllocator hntFieldsAllocator(const std::string& modelPath,
                                                    const std::string& roadmapPath = "");
}  // namespace ompl_hnt
