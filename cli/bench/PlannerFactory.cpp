#include "PlannerFactory.h"

#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "HNTFieldsFromOptions.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/ompl/FMMPlanner.h"

namespace ompl_hnt::cli
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    const char* const kPlannerNames =
        "HNTFields (guided), HNTFields-field, HNTFields-mpc, HNTFields-gradient (each with an optional "
        "@LABEL "
        "of --extra-model), RRTConnect, LazyPRM, PRMstar, RRTstar, BITstar, AITstar (each of the last three "
        "also with -learned), FMM";

    namespace
    {
        bool endsWith(const std::string& text, const std::string& suffix)
        {
            return text.size() > suffix.size() &&
                   text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
        }

        /** The model of a planner named BASE@LABEL (from --extra-model LABEL=PATH), else --model. */
        std::string modelFor(const std::string& name, const PlannerSources& s)
        {
            const std::size_t at = name.find('@');
            if (at == std::string::npos)
                return s.model;
            if (name.substr(at + 1) == "untrained" && !s.untrainedModel.empty())
                return s.untrainedModel;
            const std::string label = name.substr(at + 1) + "=";
            for (const auto& entry : s.extraModels)
                if (entry.compare(0, label.size(), label) == 0)
                    return entry.substr(label.size());
            throw ArgumentError("planner '" + name + "': no --extra-model " + label + "PATH");
        }

        /** BIT* without progress properties: OMPL 1.5.2's read its graph's sizes from structures its search
           is changing, and Benchmark's sampling thread crashed on them. */
        class UnsampledBITstar : public og::BITstar
        {
          public:
            explicit UnsampledBITstar(const ob::SpaceInformationPtr& si) : og::BITstar(si)
            {
                plannerProgressProperties_.clear();
            }
        };

        /** RRTstar, BITstar, AITstar, with or without -learned; null for other names. */
        ob::PlannerPtr makeOptimiser(const std::string& name, const ob::SpaceInformationPtr& si,
                                     const PlannerSources& s)
        {
            const std::string informed = withoutLearned(name);
            const bool learned = informed != name;
            if (learned && s.objective != "time")
                throw ArgumentError(
                    "planner '" + name +
                    "': the learned heuristic bounds travel time, not length (--objective time)");
            ob::PlannerPtr planner;
            if (informed == "RRTstar")
                planner = std::make_shared<og::RRTstar>(si);
            else if (informed == "BITstar")
            {
                auto bit = std::make_shared<UnsampledBITstar>(si);
                // A learned heuristic can overestimate somewhere, and OMPL 1.5.2's BIT* then prunes vertices
                // of its own best path and crashes publishing it (ompl/ompl#949, #1317): no pruning with it.
                bit->setPruning(!learned);
                // Under length bench measures feasibility, as the PRM family stops at its first solution
                // without an objective; BIT* would improve its path until the limit.
                bit->setStopOnSolnImprovement(s.objective == "length");
                planner = bit;
            }
            else if (informed == "AITstar")
                planner = std::make_shared<og::AITstar>(si);
            if (planner && learned)
                planner->setName(name);  // BIT* keeps its own default name ("kBITstar"): results use ours
            return planner;
        }
    }  // namespace

    ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                               const std::shared_ptr<const Scene>& scene, const PlannerSources& s)
    {
        const std::string base = name.substr(0, name.find('@'));
        // A model's roadmap sits beside it, except for --model when --roadmap says otherwise.
        const std::string model = base.rfind("HNTFields", 0) == 0 ? modelFor(name, s) : "";
        const std::string roadmap = model == s.model ? s.roadmap : "";
        if (base == "HNTFields" || base == "HNTFields-guided")
            return makeHNTFields(si, model, roadmap, "guided", s.settings, name);
        if (base == "HNTFields-mpc" || base == "HNTFields-gradient" || base == "HNTFields-field")
            return makeHNTFields(si, model, roadmap, base.substr(10), s.settings, name);
        if (name == "FMM")
            return std::make_shared<FMMPlanner>(si, std::make_shared<const SpeedField>(scene),
                                                defaultFmmResolution(*scene));
        if (name == "RRTConnect")
            return std::make_shared<og::RRTConnect>(si);
        if (name == "LazyPRM")
            return std::make_shared<og::LazyPRM>(si);
        if (name == "PRMstar")
            return std::make_shared<og::PRMstar>(si);
        if (auto optimiser = makeOptimiser(name, si, s))
            return optimiser;
        throw ArgumentError("unknown planner '" + name + "' (choose from " + kPlannerNames + ")");
    }

    std::string withoutLearned(const std::string& name)
    {
        const std::string suffix = "-learned";
        return endsWith(name, suffix) ? name.substr(0, name.size() - suffix.size()) : name;
    }

    bool isSampling(const std::string& name)
    {
        return name.rfind("HNTFields", 0) != 0 && name != "FMM";
    }

    bool optimisesUntilTheLimit(const std::string& name)
    {
        const std::string base = withoutLearned(name);
        return base == "PRMstar" || base == "RRTstar" || base == "BITstar" || base == "AITstar";
    }

    bool namesUntrained(const std::vector<std::string>& planners)
    {
        for (const std::string& name : planners)
            if (endsWith(name, "@untrained"))
                return true;
        return false;
    }
}  // namespace ompl_hnt::cli
