#pragma once

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <cstdint>
#include <memory>
#include <string>

#include "ompl_hnt/inference/FieldInference.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    /**
       @anchor gHNTFields
       @par Short description
       HNTFields reads paths from a learned travel-time field T(q_start, q_goal) by sampling-based MPC, by
       default guided along the sparse sphere roadmap the field was trained with (FieldInference lists the
       inference modes). Every motion is checked with the space's motion validator and the path is validated
       again before it is returned; setup() never throws, so one bad model does not stop a Benchmark (see
       setupError()). Goals are sampleable regions, all starts and goal states planned in one batch. Under an
       objective whose costs add up, shortcuts never raise the cost and a relaxation lowers it. The parameters
       are in the README's table (inferenceParameters(), \c inference, \c seed, \c model_path,
       \c roadmap_path, \c allow_other_scene).
       @par External documentation
       R. Ni, Y. Liu and A. H. Qureshi, Weakly-supervised Learning for Physics-informed Neural Motion Planning
       via Sparse Roadmap (H-NTFields), arXiv:2604.13204, 2026.
       <a href="https://arxiv.org/abs/2604.13204">[arXiv]</a>
    */
    class MotionMemo;
    class FreeSpaceComponents;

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
        /** \brief The tag of the roadmap's vertices in getPlannerData() (the path's carry OMPL's default, 0).
         */
        static constexpr int kRoadmapVertexTag = 1;

        /** \brief The last path's states and edges, then the roadmap the planner used (its nodes' centres,
            tagged kRoadmapVertexTag, and its edges weighted by their travel times), as OMPL's planners
            export their trees; with the MPC statistics as properties ("mpc steps INTEGER",
            "fallbacks INTEGER", "rescues INTEGER", "rejected rollouts INTEGER") and the last solve()'s own
            duration, "own time REAL" (OMPL's Benchmark "time REAL" adds its per-run threads). The roadmap's
           states live until the planner loads another roadmap or is destroyed. */
        void getPlannerData(ompl::base::PlannerData& data) const override;

        /** \brief Why the last setup() failed, or empty when it succeeded. */
        const std::string& setupError() const { return setupError_; }
        /** \brief Rethrows what made the last setup() fail (FileError, ArgumentError, ...); nothing if it
            succeeded. For programs that prefer exceptions to statuses. */
        void rethrowSetupError() const;

        /** \brief Plans many start-goal pairs at once (one network call per MPC iteration for all of
            them), in the model's coordinates; the planner must be set up. Paths are valid but not
            re-validated here. Under a scene's discrete check (a SceneValidityChecker whose scene checks
            motions discretely) a path that the exact check does not certify, one that grazes an obstacle
            between checked states, is planned again under both checks. Throws ArgumentError when the
            planner is not set up or setup() failed. */
        std::vector<InferenceResult> planBatch(const std::vector<Query>& queries,
                                               const ompl::base::PlannerTerminationCondition& ptc) const;

        /** \brief The path the last solve() found, as it found it (null before one): the problem's solution
            is a copy, which a caller may simplify in place, as OMPL's Benchmark and SimpleSetup do. */
        std::shared_ptr<const ompl::geometric::PathGeometric> lastPath() const { return lastPath_; }
        /** \brief Whether the last solve() refused its problem as infeasible, returning ABORT at once
           (OMPL 1.5 has no INFEASIBLE status): every start and its goal lie in separate pieces of a free
           space whose pieces are known exactly (FreeSpaceComponents::exactFor; planner data "apart"). */
        bool lastProblemInfeasible() const { return apart_; }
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
        /** \name The inference knobs
            Their meanings and ranges are inferenceParameters() (the README's table); setup() checks them. */
        ///@{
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
        void setRescuePatience(unsigned steps) { options_.rescuePatience = steps; }
        unsigned getRescuePatience() const { return static_cast<unsigned>(options_.rescuePatience); }
        void setMaxSteps(unsigned steps) { options_.maxSteps = steps; }
        unsigned getMaxSteps() const { return static_cast<unsigned>(options_.maxSteps); }
        void setShortcut(bool shortcut) { options_.shortcut = shortcut; }
        bool getShortcut() const { return options_.shortcut; }
        void setRelaxSweeps(unsigned sweeps) { options_.relaxSweeps = sweeps; }
        unsigned getRelaxSweeps() const { return static_cast<unsigned>(options_.relaxSweeps); }
        void setSeed(unsigned seed) { options_.seed = seed; }
        unsigned getSeed() const { return static_cast<unsigned>(options_.seed); }
        ///@}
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
        /** \brief After an exact path, under the problem's optimization objective, go on improving it (OMPL's
            objective-aware random shortcuts, starting from the best exact path of this or an
            earlier solve) until the time ends, the objective is satisfied or two rounds in a row gain under
           0.1 %; each better path is added to the problem and reported to its intermediate-solution callback.
            Objectives whose costs do not add up along a path (maximin clearance) are not improved. On by
            default (parameter \c anytime); off, solve() returns its first path. */
        void setAnytime(bool anytime) { anytime_ = anytime; }
        /** \brief Whether solve() improves its first path under an objective. */
        bool getAnytime() const { return anytime_; }
        /** \brief Guided and field inference: when no path reached its goal (start and goal in different
            roadmap components, a walk that failed), run OMPL's RRT-Connect on the SpaceInformation for the
            rest of the time, so HNTFields does not fail where a sampling planner succeeds. On by default
            (parameter \c fallback); the planner data's "sampled" property is 1 when it found the path. The
            pure field modes (mpc, gradient) never fall back: they measure the field alone. */
        void setFallback(bool fallback) { fallback_ = fallback; }
        /** \brief Whether guided and field inference fall back to RRT-Connect. */
        bool getFallback() const { return fallback_; }
        /** \brief Add each path the sampling fallback finds to the roadmap this planner holds in memory
            (SphereRoadmap::withPath: its states become nodes joined to their nearest nodes in sight), so the
            next query there is guided and the components it crosses are joined; the roadmap's file is left
            alone, and clear() keeps what was added (it is the planner's learned map, as its field is). On by
            default (parameter \c remember_fallbacks). */
        void setRememberFallbacks(bool remember) { rememberFallbacks_ = remember; }
        /** \brief Whether fallback paths are added to the roadmap in memory. */
        bool getRememberFallbacks() const { return rememberFallbacks_; }

      private:
        void declareParams();
        void configure();
        bool needsRoadmap() const;
        /** The field and roadmap from model_path (and roadmap_path) through loadModel(). */
        void loadModelFiles();
        /** Checks a field given to the constructor against the scene; loads roadmap_path if set. */
        void checkGivenModel();
        const Scene* scene() const;
        /** The validity checker's scene (null: the user's own checker). */
        std::shared_ptr<const Scene> checkerScene() const;
        /** The scene the roadmap's joins use: the validity checker's, or with the user's own checker the
            scene \e model names, if it is the one the model was trained in; else throws ArgumentError. */
        std::shared_ptr<const Scene> sceneOfModel(const TimeFieldModel& model) const;
        bool motionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
        /** planBatch(); a query without a roadmap route is walked by MPC only where \e mpcWithoutRoute. */
        std::vector<InferenceResult> planQueries(const std::vector<Query>& queries,
                                                 const ompl::base::PlannerTerminationCondition& ptc,
                                                 bool mpcWithoutRoute) const;
        /** The inference of \e queries with motions checked by \e check. */
        std::vector<InferenceResult> infer(const std::vector<Query>& queries,
                                           const ompl::base::PlannerTerminationCondition& ptc,
                                           FieldInference::MotionCheck check, bool mpcWithoutRoute) const;
        /** Plans again, under the exact check too, the reached paths of \e results that it does not
            certify, where the scene checks motions discretely. */
        void certify(const std::vector<Query>& queries, const ompl::base::PlannerTerminationCondition& ptc,
                     bool mpcWithoutRoute, std::vector<InferenceResult>& results) const;
        /** The problem objective's cost of the motion a -> b (null without an objective). */
        FieldInference::MotionCost motionCost() const;
        double pathCost(const std::vector<Eigen::VectorXd>& path) const;

        std::vector<Query> queriesOfProblem(const ompl::base::PlannerTerminationCondition& ptc,
                                            ompl::base::PlannerStatus* status);
        std::shared_ptr<ompl::geometric::PathGeometric> validPrefix(const std::vector<Eigen::VectorXd>& path,
                                                                    bool* complete) const;
        /** Plans \e queries by the chosen inference, keeps the best result and its valid prefix (lastResult_,
            lastPath_); whether that reaches a goal. */
        bool walk(const std::vector<Query>& queries, const ompl::base::PlannerTerminationCondition& ptc);
        /** solve() without its timer. */
        ompl::base::PlannerStatus plan(const ompl::base::PlannerTerminationCondition& ptc);
        /** Adds a fallback's path to roadmap_ where the roadmap's scene finds its states free. */
        void remember(const ompl::geometric::PathGeometric& path);
        /** Whether the path's last state is nearer the goal (its distance) than its first. */
        bool endsNearerTheGoal(const ompl::geometric::PathGeometric& path) const;
        /** Whether no query can have a path: the space's scene knows its free space's pieces exactly
            (FreeSpaceComponents::exactFor) and every start lies in another piece than its goal. */
        bool provenApart(const std::vector<Query>& queries);

        std::shared_ptr<const TimeField> field_;
        std::shared_ptr<const SphereRoadmap> roadmap_;
        InferenceOptions options_;
        std::string modelPath_, roadmapPath_;
        bool allowOtherScene_ = false;
        bool anytime_ = true;
        bool fallback_ = true;
        bool rememberFallbacks_ = true;
        bool sampled_ = false;  // the last solve's path came from the sampling fallback
        bool apart_ = false;    // the last solve's starts and goals lie in separate pieces of the free space
        std::shared_ptr<const FreeSpaceComponents> pieces_;  // of the scene of this fingerprint, when exact
        std::uint64_t piecesOfScene_ = 0;
        std::string setupError_;
        std::exception_ptr setupFailure_;
        ompl::base::State *from_ = nullptr, *to_ = nullptr;  // scratch states for motion checks
        std::unique_ptr<MotionMemo> motions_;                // the validator's verdicts in this solve
        void addRoadmapToPlannerData(ompl::base::PlannerData& data) const;
        void freeRoadmapStates() const;
        mutable std::vector<ompl::base::State*> roadmapStates_;  // the roadmap's nodes, for planner data
        // The roadmap they were made for (weak: a roadmap that remember() replaced may be freed, and another
        // may be made at its address).
        mutable std::weak_ptr<const SphereRoadmap> statesOfRoadmap_;
        std::shared_ptr<ompl::geometric::PathGeometric> lastPath_;
        InferenceResult lastResult_;
        double lastSolveSeconds_ = 0;
    };

    /** \brief A PlannerAllocator for HNTFields with model file \e modelPath (and \e roadmapPath, empty:
        beside the model), for code that configures planners by name (SimpleSetup::setPlannerAllocator,
        MoveIt-style planner configurations). */
    ompl::base::PlannerAllocator hntFieldsAllocator(const std::string& modelPath,
                                                    const std::string& roadmapPath = "");
}  // namespace ompl_hnt
