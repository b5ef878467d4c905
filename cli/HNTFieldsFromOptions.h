#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ompl_hnt/ompl/HNTFields.h"

namespace ompl_hnt::cli
{
    /** \brief An HNTFields planner for \e si from a model file and its roadmap (the one saved beside it when
        \e roadmap is empty), named \e name, with \e inference and the
       "param=value" \e settings, set up (so a mismatch throws here). */
    std::shared_ptr<HNTFields> makeHNTFields(const ompl::base::SpaceInformationPtr& si,
                                             const std::string& model, const std::string& roadmap,
                                             const std::string& inference,
                                             const std::vector<std::string>& settings = {},
                                             const std::string& name = "HNTFields");
}  // namespace ompl_hnt::cli
