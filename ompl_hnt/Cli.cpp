#include "Cli.h"

#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Parse.h"

namespace ompl_hnt::cli
{
    Eigen::VectorXd parsePoint(const std::string& text, const std::string& what)
    {
        std::vector<double> values;
        std::stringstream in(text);
        std::string item;
        while (std::getline(in, item, ','))
        {
            const std::optional<double> v = parseNumber(item);
            if (!v)
                throw ArgumentError(what + ": '" + text + "' is not a point like 1.5,2 or 1,2,0.5");
            values.push_back(*v);
        }
        if (values.empty() || text.back() == ',')
            throw ArgumentError(what + ": '" + text + "' is not a point like 1.5,2 or 1,2,0.5");
        return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    }

    nlohmann::json toJson(const Eigen::VectorXd& q)
    {
        return std::vector<double>(q.data(), q.data() + q.size());
    }

    nlohmann::json boundsJson(const Scene& scene)
    {
        nlohmann::json bounds = nlohmann::json::array();
        for (std::size_t i = 0; i < scene.dimension(); ++i)
        {
            const auto k = static_cast<Eigen::Index>(i);
            bounds.push_back({scene.bounds().lo()[k], scene.bounds().hi()[k]});
        }
        return bounds;
    }

    double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    void addSceneArgument(CLI::App& cmd, std::string& scene)
    {
        cmd.add_option("scene", scene,
                       "Scene: a Moving AI .map file, a JSON scene file, or a generator string such as "
                       "gen:rooms2d?rows=3&cols=3&seed=1")
            ->required();
    }
}  // namespace ompl_hnt::cli
