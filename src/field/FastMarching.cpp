#include "ompl_hnt/field/FastMarching.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();

        // One axis' upwind term of the discrete Eikonal equation: alpha * (T - c).
        struct Term
        {
            double alpha, c;
        };

        // Solves sum_k alpha_k^2 (T - c_k)^2 = 1 / F^2, adding axes in increasing c while the solution stays
        // above the next c (the usual upwind causality); NaN when the quadratic has no real root.
        double solveTerms(std::vector<Term>& terms, double speed)
        {
            std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) { return a.c < b.c; });
            double a = 0, b = 0, c = -1.0 / (speed * speed), t = kInf;
            for (std::size_t k = 0; k < terms.size(); ++k)
            {
                const double a2 = terms[k].alpha * terms[k].alpha;
                a += a2;
                b -= 2.0 * a2 * terms[k].c;
                c += a2 * terms[k].c * terms[k].c;
                const double disc = b * b - 4.0 * a * c;
                if (disc < 0)
                    return k == 0 ? std::numeric_limits<double>::quiet_NaN() : t;
                t = (-b + std::sqrt(disc)) / (2.0 * a);
                if (k + 1 == terms.size() || t <= terms[k + 1].c)
                    break;
            }
            return t;
        }
    }  // namespace

    TimeGrid::TimeGrid(RegularGrid grid, std::vector<double> times, Eigen::VectorXd source)
        : grid_(std::move(grid)), times_(std::move(times)), source_(std::move(source))
    {
    }

    double TimeGrid::time(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        double sum = 0, weights = 0;
        grid_.forEachCorner(q,
                            [&](std::size_t i, double w)
                            {
                                if (std::isfinite(times_[i]) && w > 0)
                                {
                                    sum += w * times_[i];
                                    weights += w;
                                }
                            });
        return weights > 0 ? sum / weights : kInf;
    }

    Eigen::VectorXd TimeGrid::nodeGradient(std::size_t index) const
    {
        const std::size_t d = grid_.dimension();
        Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d));
        for (std::size_t a = 0; a < d; ++a)
        {
            const int i = grid_.coordinate(index, a);
            const std::size_t s = grid_.stride(a);
            const double h = grid_.spacing()[static_cast<Eigen::Index>(a)];
            const double lo = i > 0 ? times_[index - s] : kInf;
            const double hi = i + 1 < grid_.counts()[a] ? times_[index + s] : kInf;
            const double t = times_[index];
            double& ga = g[static_cast<Eigen::Index>(a)];
            if (std::isfinite(lo) && std::isfinite(hi))
                ga = (hi - lo) / (2.0 * h);
            else if (std::isfinite(hi))
                ga = (hi - t) / h;
            else if (std::isfinite(lo))
                ga = (t - lo) / h;
        }
        return g;
    }

    Eigen::VectorXd TimeGrid::gradient(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        Eigen::VectorXd sum = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(grid_.dimension()));
        double weights = 0;
        grid_.forEachCorner(q,
                            [&](std::size_t i, double w)
                            {
                                if (std::isfinite(times_[i]) && w > 0)
                                {
                                    sum += w * nodeGradient(i);
                                    weights += w;
                                }
                            });
        return weights > 0 ? Eigen::VectorXd(sum / weights) : sum;
    }

    FastMarching::FastMarching(RegularGrid grid, std::vector<double> speed)
        : grid_(std::move(grid)), speed_(std::move(speed))
    {
        if (speed_.size() != grid_.size())
            throw ArgumentError("fast marching: " + std::to_string(speed_.size()) + " speeds for " +
                                std::to_string(grid_.size()) + " grid nodes");
        for (double s : speed_)
            if (!(s >= 0.0) || !std::isfinite(s))
                throw ArgumentError("fast marching: speeds must be finite and >= 0");
    }

    FastMarching::FastMarching(const SpeedField& field, int resolution)
        : FastMarching(RegularGrid(field.scene().bounds(), resolution),
                       field.sample(RegularGrid(field.scene().bounds(), resolution)))
    {
    }

    double FastMarching::update(std::size_t index, const std::vector<double>& times,
                                const std::vector<std::uint8_t>& known) const
    {
        std::vector<Term> second, first;
        for (std::size_t a = 0; a < grid_.dimension(); ++a)
        {
            const int i = grid_.coordinate(index, a);
            const int n = grid_.counts()[a];
            const std::size_t s = grid_.stride(a);
            const double h = grid_.spacing()[static_cast<Eigen::Index>(a)];
            // The known neighbour on the cheaper side is the upwind one.
            double t1 = kInf, t2 = kInf;
            for (int dir : {-1, 1})
            {
                if (i + dir < 0 || i + dir >= n)
                    continue;
                const std::size_t j = dir < 0 ? index - s : index + s;
                if (!known[j] || times[j] >= t1)
                    continue;
                t1 = times[j];
                const bool hasSecond = i + 2 * dir >= 0 && i + 2 * dir < n;
                const std::size_t k = dir < 0 ? j - s : j + s;
                t2 = hasSecond && known[k] && times[k] <= t1 ? times[k] : kInf;
            }
            if (!std::isfinite(t1))
                continue;
            first.push_back({1.0 / h, t1});
            second.push_back(std::isfinite(t2) ? Term{1.5 / h, (4.0 * t1 - t2) / 3.0} : Term{1.0 / h, t1});
        }
        if (first.empty())
            return kInf;
        const double t = solveTerms(second, speed_[index]);
        return std::isnan(t) ? solveTerms(first, speed_[index]) : t;
    }

    std::optional<TimeGrid> FastMarching::solve(const Eigen::Ref<const Eigen::VectorXd>& source,
                                                const std::function<bool()>& stop) const
    {
        grid_.bounds().checkPoint(source, "fast marching source");
        std::vector<double> times(grid_.size(), kInf);
        std::vector<std::uint8_t> known(grid_.size(), 0);
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> trial;

        // Seed: the free corners of the source's cell, at straight-line time. Seeding farther out could
        // reach across a wall one cell thick.
        const Eigen::VectorXd u = (source - grid_.bounds().lo()).cwiseQuotient(grid_.spacing()).array() - 0.5;
        const double sourceSpeed = speed_[grid_.nearestNode(source)];
        for (std::size_t i = 0; i < grid_.size(); ++i)
        {
            bool near = speed_[i] > 0;
            for (std::size_t a = 0; a < grid_.dimension() && near; ++a)
                near = std::abs(grid_.coordinate(i, a) - u[static_cast<Eigen::Index>(a)]) < 1.0;
            if (!near)
                continue;
            const double s = sourceSpeed > 0 ? 0.5 * (sourceSpeed + speed_[i]) : speed_[i];
            times[i] = (grid_.position(i) - source).norm() / s;
            known[i] = 1;
        }
        for (std::size_t i = 0; i < grid_.size(); ++i)
            if (known[i])
                trial.push({times[i], i});
        if (trial.empty())
            throw ArgumentError("fast marching source (" + formatPoint(source) +
                                ") has no free grid node near it");
        std::fill(known.begin(), known.end(), 0);

        std::size_t popped = 0;
        while (!trial.empty())
        {
            const auto [t, i] = trial.top();
            trial.pop();
            if (known[i] || t > times[i])
                continue;
            known[i] = 1;
            if (stop && (++popped & 4095u) == 0 && stop())
                return std::nullopt;
            for (std::size_t a = 0; a < grid_.dimension(); ++a)
                for (int dir : {-1, 1})
                {
                    const int c = grid_.coordinate(i, a) + dir;
                    if (c < 0 || c >= grid_.counts()[a])
                        continue;
                    const std::size_t j = dir < 0 ? i - grid_.stride(a) : i + grid_.stride(a);
                    if (known[j] || speed_[j] <= 0)
                        continue;
                    const double candidate = update(j, times, known);
                    if (candidate < times[j])
                    {
                        times[j] = candidate;
                        trial.push({candidate, j});
                    }
                }
        }
        return TimeGrid(grid_, std::move(times), source);
    }

    int defaultFmmResolution(const Scene& scene)
    {
        if (const OccupancyGrid* map = scene.occupancyGrid())
        {
            const int cells = std::max(map->width(), map->height());
            return cells * std::max(1, (256 + cells - 1) / cells);
        }
        return scene.dimension() == 2 ? 256 : 64;
    }
}  // namespace ompl_hnt
