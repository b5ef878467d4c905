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

    TriangleBvh::TriangleBvh(const TriangleMesh& mesh)
    {
        triangles_.reserve(mesh.triangles.size());
        for (const auto& t : mesh.triangles)
            triangles_.push_back({mesh.vertices.at(t[0]), mesh.vertices.at(t[1]), mesh.vertices.at(t[2])});
        nodes_.reserve(2 * triangles_.size() / kLeafTriangles + 1);
        build(0, static_cast<int>(triangles_.size()));
    }

    int TriangleBvh::build(int first, int count)
    {
        const int index = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        Eigen::AlignedBox3d box, centres;
        for (int i = first; i < first + count; ++i)
        {
            for (const Vector& v : triangles_[i])
                box.extend(v);
            centres.extend((triangles_[i][0] + triangles_[i][1] + triangles_[i][2]) / 3);
        }
        nodes_[index].box = box;
        if (count <= kLeafTriangles)
        {
            nodes_[index].first = first;
            nodes_[index].count = count;
            return index;
        }
        // Halve the triangles at the median centre along the longest side of the centres' box.
        Eigen::Index axis;
        centres.sizes().maxCoeff(&axis);
        const int half = count / 2;
        std::nth_element(
            triangles_.begin() + first, triangles_.begin() + first + half, triangles_.begin() + first + count,
            [axis](const Triangle& u, const Triangle& v)
            { return u[0][axis] + u[1][axis] + u[2][axis] < v[0][axis] + v[1][axis] + v[2][axis]; });
        build(first, half);
        const int right = build(first + half, count - half);
        nodes_[index].right = right;
        return index;
    }

    double TriangleBvh::distance(const Eigen::Vector3d& p, Eigen::Vector3d& nearest, double below) const
    {
        double best = below * below;
        if (triangles_.empty() || !(nodes_.front().box.squaredExteriorDistance(p) < best))
            return below;
        bool found = false;
        std::array<int, 64> stack;  // depth of a median split: log2 of the triangles, far below 64
        int top = 0;
        stack[top++] = 0;
        while (top > 0)
        {
            const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
            if (!(node.box.squaredExteriorDistance(p) < best))
                continue;
            if (node.right < 0)
            {
                for (int i = node.first; i < node.first + node.count; ++i)
                {
                    const Triangle& t = triangles_[static_cast<std::size_t>(i)];
                    const Vector q = nearestOnTriangle(p, t[0], t[1], t[2]);
                    const double d = (q - p).squaredNorm();
                    if (d < best)
                    {
                        best = d;
                        nearest = q;
                        found = true;
                    }
                }
                continue;
            }
            // The nearer child last, so that it is searched first.
            const int left = static_cast<int>(&node - nodes_.data()) + 1;
            const bool leftNearer =
                nodes_[static_cast<std::size_t>(left)].box.squaredExteriorDistance(p) <
                nodes_[static_cast<std::size_t>(node.right)].box.squaredExteriorDistance(p);
            stack[top++] = leftNearer ? node.right : left;
            stack[top++] = leftNearer ? left : node.right;
        }
        return found ? std::sqrt(best) : below;
    }
}  // namespace ompl_hnt
