#pragma once

#include <ompl/base/Planner.h>

#include <memory>
#include <string>
#include <vector>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt::cli
{
    /** \brief Where bench's planners find their models, and how HNTFields is set. */
    struct PlannerSources
    {
        std::string model;                     ///< --model
        std::string roadmap;                   ///< --roadmap (empty: the one beside --model)
        std::vector<std::string> extraModels;  ///< LABEL=PATH, for planners named BASE@LABEL
        std::string untrainedModel;            ///< BASE@untrained: the control made for the run
        std::vector<std::string> settings;     ///< HNTFields' PARAM=VALUE
        std::string objective = "length";      ///< length | time (the -learned planners need time)
    };

    /** \brief The planners bench knows, for --planners' help and errors. */
    extern const char* const kPlannerNames;

    /** \brief The planner named \e name for \e si: HNTFields[-guided|-field|-mpc|-gradient][@LABEL], FMM,
        RRTConnect, LazyPRM, PRMstar, RRTstar, BITstar, AITstar (the last three also -learned, the field in
        TravelTimeObjective's heuristic). Throws ArgumentError for an unknown name or a missing model. */
    ompl::base::PlannerPtr makePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                       const std::shared_ptr<const Scene>& scene,
                                       const PlannerSources& sources);

    /** \brief The planner behind BITstar-learned and the like; other names are their own. */
    std::string withoutLearned(const std::string& name);

    /** \brief Whether OMPL users simplify this planner's paths (their time includes it); HNTFields and FMM
        return theirs shortcut already. */
    bool isSampling(const std::string& name);

    /** \brief Anytime optimisers: they improve their solution until the limit by design, so they always end
        a little past it (and simplification comes on top). */
    bool optimisesUntilTheLimit(const std::string& name);

    /** \brief Whether a name in the comma-separated \e planners ends in "@untrained". */
    bool namesUntrained(const std::vector<std::string>& planners);
}  // namespace ompl_hnt::cli
