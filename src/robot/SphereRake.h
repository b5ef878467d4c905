#pragma once
// Library-internal: the collision core of a sphere-model robot for a batch of configurations at once (VAMP's
// "rake"): forward kinematics of the spheres and their tests against boxes, cylinders and spheres, one
// configuration per SIMD lane, in float32 with a margin that keeps every answer conservative. Its one
// translation unit (SphereRake.cpp) is compiled for the build machine's widest vectors, like the network's
// products, so this interface is plain data: no Eigen crosses it (see src/nn/NativeProducts.h).
#include <cstddef>
#include <utility>
#include <vector>

#include "geometry/FlatObstacle.h"

namespace ompl_hnt::rake
{
    enum class Joint
    {
        Fixed,
        Revolute,
        Prismatic
    };

    /** A link of the tree, parents first: its pose is parent * origin * the joint's motion about \e axis. */
    struct Body
    {
        int parent = -1;
        float rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< origin's rotation, row-major
        float translation[3] = {0, 0, 0};                 ///< origin's translation
        Joint kind = Joint::Fixed;
        float axis[3] = {0, 0, 1};
        int active = -1;  ///< index in q, or -1: the joint stays at \e value
        float value = 0;
        float reach = 0;  ///< radius about the link frame's origin that holds every sphere of the link
        int firstSphere = 0, endSphere = 0;
    };

    struct Sphere
    {
        float centre[3];  ///< in its body's frame
        float radius;
    };

    /** Two links checked against each other: the sphere pairs [firstPair, endPair) of Model::pairs. */
    struct BodyPair
    {
        int a, b, firstPair, endPair;
        std::vector<int> path;  ///< active joints that move one link and not the other
    };

    struct Model
    {
        std::size_t joints = 0;
        std::vector<Body> bodies;
        std::vector<Sphere> spheres;
        std::vector<BodyPair> bodyPairs;
        std::vector<std::pair<int, int>> pairs;  ///< sphere indices, grouped by body pair
        /** Added to every sphere's radius: float rounding in forward kinematics stays below it, so a
            configuration the core calls free is free in double precision. */
        float margin = 0;
    };

    /** Configurations per batch: the SIMD width in floats (16 with AVX-512, 8 with AVX2). */
    std::size_t width();

    /** The instruction sets the core was compiled for, e.g. "AVX-512". */
    const char* instructionSet();

    /** Index of a configuration in collision with \e obstacles or itself among the \e count rows of \e q (row
       i at q + i * stride, the model's joints each), or \e count when all are free. \e inOrder: the first
       such index; else any (each batch stops at its first contact: a motion's check needs only whether). */
    std::size_t firstCollision(const Model& model, const std::vector<FlatObstacle>& obstacles,
                               const double* q, std::size_t stride, std::size_t count, bool inOrder);

    /** Per configuration, the least distance of a link sphere to \e obstacles (<= 0 in contact), less the
        margin: conservative in float. Writes \e count values to \e distances. */
    void obstacleDistances(const Model& model, const std::vector<FlatObstacle>& obstacles, const double* q,
                           std::size_t stride, std::size_t count, double* distances);

    /** Per configuration, how far it can move among \e obstacles along a direction whose per-joint link-point
       rates are \e rates (r_j |direction_j|) and stay free: the obstacle distance over the rates' sum and
       each body pair's gap over its own joints' rates (a pair its joints do not move only must not touch), <=
       0 in collision; conservative in float. Writes \e count values to \e steps. */
    void freeSteps(const Model& model, const std::vector<FlatObstacle>& obstacles, const double* q,
                   std::size_t stride, std::size_t count, const double* rates, double* steps);
}  // namespace ompl_hnt::rake
