#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ompl_hnt/ompl/HNTFields.h"

namespace ompl_hnt::cli
{
    /** \brief Sets the planner's parameters from "param=value" \e settings, each parsed as OMPL's ParamSet
        parses it; throws ArgumentError naming \e option and the setting for an unknown parameter (with the
        nearest names) or a malformed or out-of-range value. */
    void setPlannerParameters(HNTFields& planner, const std::vector<std::string>& settings,
                              const std::string& option = "--set");

    /** \brief OMPL's name of \e status, or "Infeasible" where the planner proved that no path exists
        (HNTFields::lastProblemInfeasible; OMPL 1.5 names that status, ABORT, "Unknown status"). */
    std::string statusText(const HNTFields& planner, const ompl::base::PlannerStatus& status);

    /** \brief Sets the planner up, throwing what setup() would log (the model that does not fit, ...). */
    void setUpOrThrow(HNTFields& planner);

    /** \brief An HNTFields planner for \e si from a model file and its roadmap (the one saved beside it when
        \e roadmap is empty), named \e name, with \e inference and the
       "param=value" \e settings, set up (so a mismatch throws here). */
    std::shared_ptr<HNTFields> makeHNTFields(const ompl::base::SpaceInformationPtr& si,
                                             const std::string& model, const std::string& roadmap,
                                             const std::string& inference,
                                             const std::vector<std::string>& settings = {},
                                             const std::string& name = "HNTFields");
}  // namespace ompl_hnt::cli
