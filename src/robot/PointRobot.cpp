#include <cmath>
#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/CollisionWorld.h"
#include "ompl_hnt/robot/Robot.h"
#include "ompl_hnt/util/Fingerprint.h"

namespace ompl_hnt
{
    PointRobot::PointRobot(std::size_t dimension, double radius) : dimension_(dimension), radius_(radius)
    {
        if (dimension != 2 && dimension != 3)
            throw ArgumentError("point robot: dimension must be 2 or 3, not " + std::to_string(dimension));
        if (!(radius >= 0.0) || !std::isfinite(radius))
            throw ArgumentError("point robot: radius must be finite and >= 0");
    }

    std::string PointRobot::description() const
    {
        std::ostringstream out;
        out << "point robot, radius " << radius_;
        return out.str();
    }

    std::uint64_t PointRobot::fingerprint() const
    {
        return Fingerprint().add(std::string("point robot")).add(dimension_).add(radius_).value();
    }

    double PointRobot::clearance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::VectorXd* gradient) const
    {
        // Element-wise copies: GCC 12 warns (wrongly) on dynamic head() views of fixed 3-vectors.
        const auto n = static_cast<Eigen::Index>(dimension_);
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (Eigen::Index i = 0; i < n; ++i)
            p[i] = q[i];
        Eigen::Vector3d nearest = p;
        const double d = world.distance(p, gradient ? &nearest : nullptr);
        if (gradient)
        {
            gradient->setZero(n);
            const Eigen::Vector3d away = p - nearest;
            const double norm = away.norm();
            if (d > 0.0 && std::isfinite(d) && norm > 0.0)
                for (Eigen::Index i = 0; i < n; ++i)
                    (*gradient)[i] = away[i] / norm;
        }
        return d - radius_;
    }
}  // namespace ompl_hnt
