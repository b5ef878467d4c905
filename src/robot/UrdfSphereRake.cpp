// A UrdfRobot's sphere model for the SIMD collision core (SphereRake.h): its tree, spheres and
// self-collision sphere pairs in float, and the margin that keeps float answers conservative.
#include <algorithm>

#include "UrdfModel.h"

namespace ompl_hnt
{
    using namespace urdf_model;

    namespace
    {
        /** Float rounding of forward kinematics grows with the coordinates' size (about 10 operations a link,
            each off by 2^-24 of the robot's reach); the margin stays far above it. */
        constexpr double kMarginPerMetre = 5e-5;

        rake::Body rakeBody(const Body& b)
        {
            rake::Body r;
            r.parent = b.parent;
            for (int i = 0; i < 3; ++i)
            {
                r.translation[i] = static_cast<float>(b.origin.translation()[i]);
                r.axis[i] = static_cast<float>(b.axis[i]);
                for (int j = 0; j < 3; ++j)
                    r.rotation[3 * i + j] = static_cast<float>(b.origin.linear()(i, j));
            }
            r.kind = b.kind == JointKind::Revolute    ? rake::Joint::Revolute
                     : b.kind == JointKind::Prismatic ? rake::Joint::Prismatic
                                                      : rake::Joint::Fixed;
            r.active = b.active;
            r.value = static_cast<float>(b.value);
            return r;
        }
    }  // namespace

    rake::Model UrdfRobot::Model::buildRake() const
    {
        rake::Model r;
        r.joints = joints.size();
        std::vector<double> fromRoot(bodies.size(), 0.0);  // how far a body's origin can be from the world's
        double reach = 1.0;
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            const Body& b = bodies[i];
            rake::Body body = rakeBody(b);
            fromRoot[i] = (b.parent < 0 ? 0.0 : fromRoot[static_cast<std::size_t>(b.parent)]) +
                          b.origin.translation().norm() + b.travel;
            reach = std::max(reach, fromRoot[i] + sphereReach[i]);
            body.reach = static_cast<float>(sphereReach[i]);
            body.firstSphere = static_cast<int>(firstSphere[i]);
            body.endSphere = static_cast<int>(firstSphere[i + 1]);
            r.bodies.push_back(body);
        }
        for (const Sphere& s : spheres)
            r.spheres.push_back({{static_cast<float>(s.local.x()), static_cast<float>(s.local.y()),
                                  static_cast<float>(s.local.z())},
                                 static_cast<float>(s.radius)});
        for (const SelfPair& p : selfPairs)
        {
            rake::BodyPair pair{p.a, p.b, static_cast<int>(r.pairs.size()), 0, p.path};
            for (const auto& [ga, gb] : p.geometries)
                r.pairs.emplace_back(static_cast<int>(firstSphere[p.a]) + ga,
                                     static_cast<int>(firstSphere[p.b]) + gb);
            pair.endPair = static_cast<int>(r.pairs.size());
            r.bodyPairs.push_back(std::move(pair));
        }
        r.margin = static_cast<float>(kMarginPerMetre * reach);
        return r;
    }
}  // namespace ompl_hnt
