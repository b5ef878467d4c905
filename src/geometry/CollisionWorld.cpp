#include "ompl_hnt/geometry/CollisionWorld.h"

#include <fcl/fcl.h>

#include <limits>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    namespace
    {
        // 2D obstacles are prisms this tall, far beyond any scene, so that the z = 0 plane never sees
        // their caps.
        constexpr double kExtrusion = 1e6;
        // FCL distances need a shape on both sides; a vanishing sphere stands in for a query point.
        constexpr double kPointRadius = 1e-9;

        std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(int dimension, const Obstacle& o)
        {
            const bool planar = dimension == 2;
            switch (o.type)
            {
                case Obstacle::Type::Box:
                    if ((o.size.head(dimension).array() <= 0).any() || !o.size.allFinite())
                        throw ArgumentError("box obstacle with a non-positive size");
                    return std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(),
                                                       planar ? kExtrusion : o.size.z());
                case Obstacle::Type::Sphere:
                case Obstacle::Type::Cylinder:
                    if (!(o.radius > 0) || !std::isfinite(o.radius))
                        throw ArgumentError("sphere or cylinder obstacle with a non-positive radius");
                    if (planar)
                        return std::make_shared<fcl::Cylinderd>(o.radius, kExtrusion);
                    if (o.type == Obstacle::Type::Sphere)
                        return std::make_shared<fcl::Sphered>(o.radius);
                    if (!(o.height > 0) || !std::isfinite(o.height))
                        throw ArgumentError("cylinder obstacle with a non-positive height");
                    return std::make_shared<fcl::Cylinderd>(o.radius, o.height);
                case Obstacle::Type::Mesh:
                {
                    if (planar)
                        throw ArgumentError("mesh obstacles need a 3D scene");
                    if (!o.mesh || o.mesh->triangles.empty())
                        throw ArgumentError("mesh obstacle without triangles");
                    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
                    model->beginModel();
                    for (const auto& t : o.mesh->triangles)
                        model->addTriangle(o.mesh->vertices[t[0]], o.mesh->vertices[t[1]],
                                           o.mesh->vertices[t[2]]);
                    model->endModel();
                    return model;
                }
            }
            throw ArgumentError("unknown obstacle type");
        }
    }  // namespace

    struct CollisionWorld::Fcl
    {
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
        fcl::DynamicAABBTreeCollisionManagerd manager;
    };

    CollisionWorld::CollisionWorld(int dimension, std::vector<Obstacle> obstacles)
        : dimension_(dimension), obstacles_(std::move(obstacles)), fcl_(std::make_unique<Fcl>())
    {
        if (dimension != 2 && dimension != 3)
            throw ArgumentError("workspace dimension must be 2 or 3, not " + std::to_string(dimension));
        std::vector<fcl::CollisionObjectd*> raw;
        for (std::size_t i = 0; i < obstacles_.size(); ++i)
        {
            const Obstacle& o = obstacles_[i];
            std::shared_ptr<fcl::CollisionGeometryd> geometry;
            try
            {
                geometry = makeGeometry(dimension, o);
            }
            catch (const ArgumentError& e)
            {
                throw ArgumentError("obstacle " + std::to_string(i) + ": " + e.what());
            }
            auto object = std::make_unique<fcl::CollisionObjectd>(geometry);
            if (o.type != Obstacle::Type::Mesh)
                object->setTranslation(planar(o.center));
            object->computeAABB();
            raw.push_back(object.get());
            fcl_->objects.push_back(std::move(object));
        }
        fcl_->manager.registerObjects(raw);
        fcl_->manager.setup();
    }

    CollisionWorld::~CollisionWorld() = default;

    Eigen::Vector3d CollisionWorld::planar(const Eigen::Vector3d& p) const
    {
        return dimension_ == 2 ? Eigen::Vector3d(p.x(), p.y(), 0.0) : p;
    }

    double CollisionWorld::distance(const Eigen::Vector3d& p, Eigen::Vector3d* nearest) const
    {
        if (fcl_->objects.empty())
            return std::numeric_limits<double>::infinity();
        static const auto point = std::make_shared<fcl::Sphered>(kPointRadius);
        fcl::CollisionObjectd query(point);
        const Eigen::Vector3d q = planar(p);
        query.setTranslation(q);
        query.computeAABB();
        fcl::DefaultDistanceData<double> data;
        data.request.enable_nearest_points = nearest != nullptr;
        fcl_->manager.distance(&query, &data, fcl::DefaultDistanceFunction);
        const double d = data.result.min_distance;
        if (d <= 0.0)
        {
            if (nearest)
                *nearest = q;
            return 0.0;
        }
        if (nearest)
            *nearest =
                data.result.o1 == point.get() ? data.result.nearest_points[1] : data.result.nearest_points[0];
        return d + kPointRadius;
    }
}  // namespace ompl_hnt
