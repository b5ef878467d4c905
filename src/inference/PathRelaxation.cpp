#include "PathRelaxation.h"

#include <cmath>

#include "ompl_hnt/util/Random.h"

namespace ompl_hnt
{
    namespace
    {
        /** \brief The path with every segment longer than \e spacing split evenly (the new states lie on
            valid straight motions, so every motion stays valid). */
        std::vector<Eigen::VectorXd> subdivided(const std::vector<Eigen::VectorXd>& path, double spacing)
        {
            std::vector<Eigen::VectorXd> out{path.front()};
            for (std::size_t k = 1; k < path.size(); ++k)
            {
                const double length = (path[k] - path[k - 1]).norm();
                const int parts =
                    spacing > 0 ? std::max(1, static_cast<int>(std::ceil(length / spacing))) : 1;
                for (int p = 1; p < parts; ++p)
                    out.push_back(path[k - 1] + (path[k] - path[k - 1]) * (double(p) / parts));
                out.push_back(path[k]);
            }
            return out;
        }

        /** \brief A random unit vector orthogonal to \e tangent (any random unit vector when the tangent is
            zero or the draw falls along it). */
        Eigen::VectorXd across(const Eigen::VectorXd& tangent, SplitMix64& random)
        {
            Eigen::VectorXd u(tangent.size());
            for (Eigen::Index i = 0; i < u.size(); ++i)
                u[i] = random.normal();
            const double t = tangent.squaredNorm();
            if (t > 0)
                u -= tangent * (u.dot(tangent) / t);
            const double n = u.norm();
            return n > 1e-12 ? Eigen::VectorXd(u / n) : across(Eigen::VectorXd::Zero(tangent.size()), random);
        }

        using Valid = std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)>;
        using Cost = std::function<double(const Eigen::VectorXd&, const Eigen::VectorXd&)>;

        /** \brief Moves path[k] by \e step where that lowers the cost of its two motions (toward the middle
           of its neighbours, or either way across the path), both motions valid; else halves \e step. Returns
            what the path's cost dropped by. */
        double relaxState(std::vector<Eigen::VectorXd>& path, std::vector<double>& segment, std::size_t k,
                          double& step, const Valid& valid, const Cost& cost, SplitMix64& random)
        {
            const Eigen::VectorXd& before = path[k - 1];
            const Eigen::VectorXd& after = path[k + 1];
            const Eigen::VectorXd middle = 0.5 * (before + after) - path[k];
            const Eigen::VectorXd side = across(after - before, random) * step;
            const double middleLength = middle.norm();
            const Eigen::VectorXd candidates[] = {
                middleLength > 0 ? Eigen::VectorXd(path[k] + middle * std::min(1.0, step / middleLength))
                                 : path[k],
                path[k] + side, path[k] - side};
            const double here = segment[k - 1] + segment[k];
            double best = here, bestIn = 0, bestOut = 0;
            const Eigen::VectorXd* chosen = nullptr;
            for (const Eigen::VectorXd& c : candidates)
            {
                const double in = cost(before, c);
                if (!(in < best))
                    continue;
                const double out = cost(c, after);
                if (in + out < best && valid(before, c) && valid(c, after))
                {
                    best = in + out;
                    bestIn = in;
                    bestOut = out;
                    chosen = &c;
                }
            }
            if (!chosen)
            {
                step *= 0.5;
                return 0;
            }
            path[k] = *chosen;
            segment[k - 1] = bestIn;
            segment[k] = bestOut;
            return here - best;
        }
    }  // namespace

    std::vector<Eigen::VectorXd> relaxPath(std::vector<Eigen::VectorXd> path, const Valid& valid,
                                           const Cost& cost, const RelaxationOptions& options,
                                           const std::function<bool()>& stop)
    {
        if (path.size() < 2)
            return path;
        path = subdivided(path, options.spacing);
        const std::size_t n = path.size();
        std::vector<double> segment(n - 1);  // segment[k]: the cost of path[k] -> path[k + 1]
        double total = 0;
        for (std::size_t k = 0; k + 1 < n; ++k)
            total += segment[k] = cost(path[k], path[k + 1]);
        std::vector<double> steps(n, options.step);
        const double smallest = options.step / 16;
        SplitMix64 random(options.seed);
        for (std::size_t sweep = 0; sweep < options.sweeps && !stop(); ++sweep)
        {
            const double before = total;
            for (std::size_t k = 1; k + 1 < n && !stop(); ++k)
                if (steps[k] >= smallest)
                    total -= relaxState(path, segment, k, steps[k], valid, cost, random);
            if (before - total < options.tolerance * before)
                break;
        }
        return path;
    }
}  // namespace ompl_hnt
