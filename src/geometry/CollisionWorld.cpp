#include "ompl_hnt/geometry/CollisionWorld.h"

#include <limits>

#include "geometry/FclGeometry.h"
#include "geometry/PrimitiveDistance.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/Bounds.h"

namespace ompl_hnt
{
    CollisionWorld::CollisionWorld(int dimension, std::vector<Obstacle> obstacles)
        : dimension_(dimension), obstacles_(std::move(obstacles)), fcl_(std::make_unique<Fcl>())
    {
        if (dimension != 2 && dimension != 3)
            throw ArgumentError("workspace dimension must be 2 or 3, not " + std::to_string(dimension));
        std::vector<fcl::CollisionObjectd*> raw;
        for (std::size_t i = 0; i < obstacles_.size(); ++i)
        {
            const Obstacle& o = obstacles_[i];
            if (!(o.reach() <= Bounds::kLargestCoordinate))
                throw ArgumentError("obstacle " + std::to_string(i) + " " +
                                    Bounds::kBeyondTheLargestCoordinate);
            std::shared_ptr<fcl::CollisionGeometryd> geometry;
            try
            {
                geometry = makeFclGeometry(dimension, o);
            }
            catch (const ArgumentError& e)
            {
                throw ArgumentError("obstacle " + std::to_string(i) + ": " + e.what());
            }
            auto object = std::make_unique<fcl::CollisionObjectd>(geometry, fclPose(dimension, o));
            object->computeAABB();
            raw.push_back(object.get());
            fcl_->objects.push_back(std::move(object));
        }
        fcl_->manager.registerObjects(raw);
        fcl_->manager.setup();
        primitives_ = std::make_unique<const PrimitiveDistance>(dimension, obstacles_);
    }

    CollisionWorld::~CollisionWorld() = default;

    void CollisionWorld::boundingBox(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const
    {
        lo.setConstant(std::numeric_limits<double>::infinity());
        hi = -lo;
        for (const Obstacle& o : obstacles_)
        {
            if (o.type == Obstacle::Type::Mesh)
            {
                for (const Eigen::Vector3d& v : o.mesh->vertices)
                {
                    lo = lo.cwiseMin(v);
                    hi = hi.cwiseMax(v);
                }
                continue;
            }
            const Eigen::Vector3d half = o.type == Obstacle::Type::Box ? Eigen::Vector3d(0.5 * o.size)
                                         : o.type == Obstacle::Type::Sphere
                                             ? Eigen::Vector3d::Constant(o.radius)
                                             : Eigen::Vector3d(o.radius, o.radius, 0.5 * o.height);
            const Eigen::Vector3d extent =
                o.type == Obstacle::Type::Sphere ? half : Eigen::Vector3d(o.rotation.cwiseAbs() * half);
            lo = lo.cwiseMin(o.center - extent);
            hi = hi.cwiseMax(o.center + extent);
        }
    }

    Eigen::Vector3d CollisionWorld::planar(const Eigen::Vector3d& p) const
    {
        return dimension_ == 2 ? Eigen::Vector3d(p.x(), p.y(), 0.0) : p;
    }

    double CollisionWorld::distance(const Eigen::Vector3d& p, Eigen::Vector3d* nearest) const
    {
        return primitives_->pointDistance(planar(p), nearest);
    }
}  // namespace ompl_hnt
