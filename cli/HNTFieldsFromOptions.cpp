#include "HNTFieldsFromOptions.h"

#include <ompl/util/Console.h>

#include "Suggestions.h"
#include "ompl_hnt/Error.h"

namespace ompl_hnt::cli
{
    void setPlannerParameters(HNTFields& planner, const std::vector<std::string>& settings,
                              const std::string& option)
    {
        for (const std::string& setting : settings)
        {
            const std::size_t eq = setting.find('=');
            if (eq == std::string::npos)
                throw ArgumentError(option + " '" + setting +
                                    "': expected PARAM=VALUE with an HNTFields parameter");
            if (!planner.params().hasParam(setting.substr(0, eq)))
            {
                std::vector<std::string> names;
                planner.params().getParamNames(names);
                throw ArgumentError(option + ": " +
                                    unknownNameMessage("HNTFields parameter", setting.substr(0, eq), names));
            }
            bool set = false;
            try
            {
                set = planner.params().setParam(setting.substr(0, eq), setting.substr(eq + 1));
            }
            catch (const std::exception&)  // OMPL's conversion refuses "nan" and the like by throwing
            {
            }
            if (!set)
                throw ArgumentError(option + " '" + setting + "': value out of range or malformed");
        }
    }

    std::string statusText(const HNTFields& planner, const ompl::base::PlannerStatus& status)
    {
        return planner.lastProblemInfeasible() ? "Infeasible" : status.asString();
    }

    void setUpOrThrow(HNTFields& planner)
    {
        {
            // What setup() would log, the exception says once, through main().
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            planner.setup();
            ompl::msg::setLogLevel(level);
        }
        planner.rethrowSetupError();
    }

    std::shared_ptr<HNTFields> makeHNTFields(const ompl::base::SpaceInformationPtr& si,
                                             const std::string& model, const std::string& roadmap,
                                             const std::string& inference,
                                             const std::vector<std::string>& settings,
                                             const std::string& name)
    {
        auto planner = std::make_shared<HNTFields>(si);
        planner->setName(name);
        planner->setModelPath(model);
        if (!roadmap.empty())  // else the one beside the model, which must be the model's own
            planner->setRoadmapPath(roadmap);
        planner->setInference(inference);
        setPlannerParameters(*planner, settings);
        setUpOrThrow(*planner);
        return planner;
    }
}  // namespace ompl_hnt::cli
