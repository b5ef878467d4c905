#pragma once
// Library-internal: a world's closed-form obstacles as plain floats, for the SIMD collision core of sphere
// robots (src/robot/SphereRake.h), which is compiled apart from Eigen.

namespace ompl_hnt
{
    /** A box (half sides), a cylinder about its local z (radius in half[0], half height in half[2]) or a
        sphere (radius in half[0]). */
    struct FlatObstacle
    {
        enum class Kind
        {
            Box,
            Cylinder,
            Sphere
        } kind;
        float centre[3];
        float toLocal[9];  ///< world -> obstacle frame, row-major
        float half[3];
        float bound;  ///< radius of a ball about centre that holds it
    };
}  // namespace ompl_hnt
