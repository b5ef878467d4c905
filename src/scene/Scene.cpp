#include "ompl_hnt/scene/Scene.h"

#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Fingerprint.h"

namespace ompl_hnt
{
    namespace
    {
        void addObstacle(Fingerprint& f, const Obstacle& o)
        {
            f.add(static_cast<int>(o.type)).add(o.radius).add(o.height);
            for (int i = 0; i < 3; ++i)
                f.add(o.center[i]).add(o.size[i]);
            for (int i = 0; i < 9; ++i)
                f.add(o.rotation(i));
            if (!o.mesh)
                return;
            f.add<std::uint64_t>(o.mesh->vertices.size()).add<std::uint64_t>(o.mesh->triangles.size());
            for (const Eigen::Vector3d& v : o.mesh->vertices)
                f.add(v.x()).add(v.y()).add(v.z());
            for (const auto& t : o.mesh->triangles)
                f.add(t);
        }

        std::uint64_t sceneFingerprint(const Bounds& bounds, const CollisionWorld& world, const Robot& robot)
        {
            Fingerprint f;
            f.add<std::uint64_t>(bounds.dimension()).add(world.dimension());
            for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(bounds.dimension()); ++i)
                f.add(bounds.lo()[i]).add(bounds.hi()[i]);
            f.add<std::uint64_t>(world.obstacles().size());
            for (const Obstacle& o : world.obstacles())
                addObstacle(f, o);
            return f.add(robot.fingerprint()).value();
        }
    }  // namespace

    Scene::Scene(std::string name, Bounds bounds, std::shared_ptr<const CollisionWorld> world,
                 std::shared_ptr<const Robot> robot, std::shared_ptr<const OccupancyGrid> grid)
        : name_(std::move(name)),
          bounds_(std::move(bounds)),
          world_(std::move(world)),
          robot_(std::move(robot)),
          grid_(std::move(grid))
    {
        if (!world_ || !robot_)
            throw ArgumentError("scene '" + name_ + "': needs a collision world and a robot");
        if (robot_->dimension() != bounds_.dimension())
            throw ArgumentError("scene '" + name_ + "': robot has dimension " +
                                std::to_string(robot_->dimension()) + " but the bounds have " +
                                std::to_string(bounds_.dimension()));
        fingerprint_ = sceneFingerprint(bounds_, *world_, *robot_);
    }

    double Scene::freeBall(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        const double inside = std::min((q - bounds_.lo()).minCoeff(), (bounds_.hi() - q).minCoeff());
        return std::min(inside, robot_->freeRadius(clearance(q)));
    }

    bool Scene::isValid(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        return q.allFinite() && bounds_.contains(q) && robot_->isFree(*world_, q);
    }

    void Scene::checkFreeState(const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& what) const
    {
        bounds_.checkPoint(q, what);
        if (!(clearance(q) > 0.0))
            throw ArgumentError(what + " (" + formatPoint(q) + ") is in collision");
    }

    std::shared_ptr<const Scene> Scene::withMotionCheck(const MotionCheck& check) const
    {
        auto scene = std::make_shared<Scene>(*this);
        scene->motionCheck_ = check;
        return scene;
    }
}  // namespace ompl_hnt
