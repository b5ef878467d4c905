#include "ompl_hnt/geometry/SceneLoader.h"

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/Generators.h"

namespace ompl_hnt
{
    namespace
    {
        bool endsWith(const std::string& s, const std::string& suffix)
        {
            return s.size() >= suffix.size() &&
                   s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
        }
    }  // namespace

    std::shared_ptr<const Scene> loadScene(const std::string& spec)
    {
        if (spec.rfind("gen:", 0) == 0)
            return generateScene(spec);
        if (endsWith(spec, ".map"))
            return loadMovingAIMap(spec);
        if (endsWith(spec, ".json"))
            return loadSceneFile(spec);
        throw ArgumentError("scene '" + spec +
                            "': expected a .map or .json file, or a gen:... generator string");
    }
}  // namespace ompl_hnt
