#include "geometry/TriangleBvh.h"

#include <algorithm>
#include <cmath>

namespace ompl_hnt
{
    namespace
    {
        constexpr int kLeafTriangles = 4;

        using Vector = Eigen::Vector3d;

        /** The point of segment ab nearest to p. */
        Vector nearestOnSegment(const Vector& p, const Vector& a, const Vector& b)
        {
            const Vector ab = b - a;
            const double length2 = ab.squaredNorm();
            const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
            return a + t * ab;
        }

        /** The point of triangle abc nearest to p, by its Voronoi regions (Ericson, Real-Time Collision
            Detection, 5.1.5); a triangle without area by its edges. */
        Vector nearestOnTriangle(const Vector& p, const Vector& a, const Vector& b, const Vector& c)
        {
            const Vector ab = b - a, ac = c - a, ap = p - a;
            if (ab.cross(ac).squaredNorm() <= 1e-24 * ab.squaredNorm() * ac.squaredNorm())
            {
                const Vector candidates[] = {nearestOnSegment(p, a, b), nearestOnSegment(p, b, c),
                                             nearestOnSegment(p, c, a)};
                return *std::min_element(std::begin(candidates), std::end(candidates),
                                         [&p](const Vector& u, const Vector& v)
                                         { return (u - p).squaredNorm() < (v - p).squaredNorm(); });
            }
            const double d1 = ab.dot(ap), d2 = ac.dot(ap);
            if (d1 <= 0 && d2 <= 0)
                return a;
            const Vector bp = p - b;
            const double d3 = ab.dot(bp), d4 = ac.dot(bp);
            if (d3 >= 0 && d4 <= d3)
                return b;
            const double vc = d1 * d4 - d3 * d2;
            if (vc <= 0 && d1 >= 0 && d3 <= 0)
                return a + d1 / (d1 - d3) * ab;
            const Vector cp = p - c;
            const double d5 = ab.dot(cp), d6 = ac.dot(cp);
            if (d6 >= 0 && d5 <= d6)
                return c;
            const double vb = d5 * d2 - d1 * d6;
            if (vb <= 0 && d2 >= 0 && d6 <= 0)
                return a + d2 / (d2 - d6) * ac;
            const double va = d3 * d6 - d5 * d4;
            if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
                return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
            const double scale = 1 / (va + vb + vc);
            return a + ab * (vb * scale) + ac * (vc * scale);
        }
    }  // namespace

    namespace
    {
        std::vector<std::array<Vector, 3>> trianglesOf(const TriangleMesh& mesh)
        {
            std::vector<std::array<Vector, 3>> out;
            out.reserve(mesh.triangles.size());
            for (const auto& t : mesh.triangles)
                out.push_back({mesh.vertices.at(t[0]), mesh.vertices.at(t[1]), mesh.vertices.at(t[2])});
            return out;
        }

        std::vector<Eigen::AlignedBox3d> boxesOf(const std::vector<std::array<Vector, 3>>& triangles)
        {
            std::vector<Eigen::AlignedBox3d> out;
            out.reserve(triangles.size());
            for (const auto& t : triangles)
                out.push_back(Eigen::AlignedBox3d(t[0]).extend(t[1]).extend(t[2]));
            return out;
        }
    }  // namespace

    TriangleBvh::TriangleBvh(const TriangleMesh& mesh)
        : triangles_(trianglesOf(mesh)), hierarchy_(boxesOf(triangles_), kLeafTriangles)
    {
    }

    double TriangleBvh::distance(const Eigen::Vector3d& p, Eigen::Vector3d& nearest, double below) const
    {
        double best2 = below * below;
        // The search takes a triangle exactly when it beats the bound it was given: keep its point then.
        const int found = hierarchy_.nearest(p, best2,
                                             [&](int i, double bound2)
                                             {
                                                 const Triangle& t = triangles_[static_cast<std::size_t>(i)];
                                                 const Vector q = nearestOnTriangle(p, t[0], t[1], t[2]);
                                                 const double d2 = (q - p).squaredNorm();
                                                 if (d2 < bound2)
                                                     nearest = q;
                                                 return d2;
                                             });
        return found < 0 ? below : std::sqrt(best2);
    }
}  // namespace ompl_hnt
