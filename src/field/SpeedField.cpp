#include "ompl_hnt/field/SpeedField.h"

#include <algorithm>
#include <cmath>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    SpeedField::SpeedField(std::shared_ptr<const Scene> scene)
        : SpeedField(scene, kDefaultMinRatio * kDefaultMaxRelative * scene->bounds().maxExtent(),
                     kDefaultMaxRelative * scene->bounds().maxExtent())
    {
    }

    SpeedField::SpeedField(std::shared_ptr<const Scene> scene, double dMin, double dMax)
        : scene_(std::move(scene)), dMin_(dMin), dMax_(dMax)
    {
        if (!scene_)
            throw ArgumentError("speed field: no scene");
        if (!std::isfinite(dMin) || !std::isfinite(dMax) || !(dMin > 0.0) || !(dMin < dMax))
            throw ArgumentError("speed field: need 0 < d_min < d_max, got d_min = " + std::to_string(dMin) +
                                ", d_max = " + std::to_string(dMax));
    }

    double SpeedField::speedFromClearance(double clearance) const
    {
        return std::clamp(clearance, dMin_, dMax_) / dMax_;
    }

    double SpeedField::speed(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::VectorXd* gradient) const
    {
        const double d = scene_->clearance(q, gradient);
        if (gradient)
        {
            if (d > dMin_ && d < dMax_)
                *gradient /= dMax_;
            else
                gradient->setZero();
        }
        return speedFromClearance(d);
    }

    void SpeedField::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& points, Eigen::VectorXd& speeds,
                              Eigen::MatrixXd* gradients) const
    {
        if (static_cast<std::size_t>(points.rows()) != scene_->dimension())
            throw ArgumentError("speed field: points have " + std::to_string(points.rows()) +
                                " rows, the scene has dimension " + std::to_string(scene_->dimension()));
        const Eigen::Index n = points.cols();
        speeds.resize(n);
        if (gradients)
            gradients->resize(points.rows(), n);
#pragma omp parallel for schedule(dynamic, 256)
        for (Eigen::Index i = 0; i < n; ++i)
        {
            Eigen::VectorXd g;
            speeds[i] = speed(points.col(i), gradients ? &g : nullptr);
            if (gradients)
                gradients->col(i) = g;
        }
    }

    std::vector<double> SpeedField::sample(const RegularGrid& grid) const
    {
        std::vector<double> speeds(grid.size());
        const auto n = static_cast<std::ptrdiff_t>(grid.size());
#pragma omp parallel for schedule(dynamic, 1024)
        for (std::ptrdiff_t i = 0; i < n; ++i)
        {
            const Eigen::VectorXd q = grid.position(static_cast<std::size_t>(i));
            const double d = scene_->clearance(q);
            speeds[static_cast<std::size_t>(i)] = d > 0.0 ? speedFromClearance(d) : 0.0;
        }
        return speeds;
    }
}  // namespace ompl_hnt
