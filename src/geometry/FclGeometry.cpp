#include "geometry/FclGeometry.h"

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    namespace
    {
        // 2D obstacles are prisms this tall, far beyond any scene, so that the z = 0 plane never sees
        // their caps.
        constexpr double kExtrusion = 1e6;
    }  // namespace

    std::shared_ptr<fcl::CollisionGeometryd> makeFclGeometry(int dimension, const Obstacle& o)
    {
        const bool planar = dimension == 2;
        switch (o.type)
        {
            case Obstacle::Type::Box:
                if ((o.size.head(dimension).array() <= 0).any() || !o.size.allFinite())
                    throw ArgumentError("box obstacle with a non-positive size");
                return std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), planar ? kExtrusion : o.size.z());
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

    fcl::Transform3d fclPose(int dimension, const Obstacle& o)
    {
        fcl::Transform3d pose = fcl::Transform3d::Identity();
        if (o.type == Obstacle::Type::Mesh)
            return pose;
        pose.translation() = dimension == 2 ? Eigen::Vector3d(o.center.x(), o.center.y(), 0.0) : o.center;
        if (dimension == 3)
            pose.linear() = o.rotation;
        return pose;
    }
}  // namespace ompl_hnt
