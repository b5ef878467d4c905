#include "ompl_hnt/geometry/Bounds.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    Bounds::Bounds(Eigen::VectorXd lo, Eigen::VectorXd hi) : lo_(std::move(lo)), hi_(std::move(hi))
    {
        if (lo_.size() != hi_.size())
            throw ArgumentError("bounds: lower and upper corners have different dimensions (" +
                                std::to_string(lo_.size()) + " and " + std::to_string(hi_.size()) + ")");
        if (lo_.size() == 0)
            throw ArgumentError("bounds: empty (dimension 0)");
        for (Eigen::Index i = 0; i < lo_.size(); ++i)
        {
            if (!std::isfinite(lo_[i]) || !std::isfinite(hi_[i]))
                throw ArgumentError("bounds: axis " + std::to_string(i) + " is not finite");
            if (std::abs(lo_[i]) > kLargestCoordinate || std::abs(hi_[i]) > kLargestCoordinate)
                throw ArgumentError("bounds: axis " + std::to_string(i) + " reaches beyond +-1e6");
            if (!(lo_[i] < hi_[i]))
                throw ArgumentError("bounds: axis " + std::to_string(i) + " is empty or inverted [" +
                                    std::to_string(lo_[i]) + ", " + std::to_string(hi_[i]) + "]");
        }
    }

    bool Bounds::contains(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        return q.size() == lo_.size() && (q.array() >= lo_.array()).all() && (q.array() <= hi_.array()).all();
    }

    double Bounds::exitFraction(const Eigen::Ref<const Eigen::VectorXd>& a,
                                const Eigen::Ref<const Eigen::VectorXd>& b) const
    {
        double t = 1.0;
        for (Eigen::Index i = 0; i < a.size(); ++i)
        {
            const double step = b[i] - a[i];
            if (b[i] > hi_[i])
                t = std::min(t, (hi_[i] - a[i]) / step);
            else if (b[i] < lo_[i])
                t = std::min(t, (lo_[i] - a[i]) / step);
        }
        return std::max(0.0, t);
    }

    void Bounds::checkPoint(const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& what) const
    {
        if (static_cast<std::size_t>(q.size()) != dimension())
            throw ArgumentError(what + " has " + std::to_string(q.size()) + " coordinates, the scene has " +
                                std::to_string(dimension()));
        if (!q.allFinite())
            throw ArgumentError(what + " is not finite");
        if (!contains(q))
            throw ArgumentError(what + " (" + formatPoint(q) + ") is outside the bounds");
    }

    std::string formatPoint(const Eigen::Ref<const Eigen::VectorXd>& q)
    {
        std::ostringstream out;
        out.precision(4);
        for (Eigen::Index i = 0; i < q.size(); ++i)
            out << (i ? "," : "") << q[i];
        return out.str();
    }

    int Bounds::firstDifferingAxis(const Bounds& other) const
    {
        const Eigen::Index d = std::min(lo_.size(), other.lo_.size());
        const double tolerance = 1e-9 * maxExtent();
        for (Eigen::Index i = 0; i < d; ++i)
            if (std::abs(lo_[i] - other.lo_[i]) > tolerance || std::abs(hi_[i] - other.hi_[i]) > tolerance)
                return static_cast<int>(i);
        return lo_.size() == other.lo_.size() ? -1 : static_cast<int>(d);
    }
}  // namespace ompl_hnt
