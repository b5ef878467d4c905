#pragma once

#include <Eigen/Core>
#include <string>

namespace ompl_hnt
{
    /** \brief An axis-aligned box [lo, hi] in R^d: the configuration-space bounds of a scene. */
    class Bounds
    {
      public:
        /** \brief The largest magnitude of a coordinate: beyond it squared distances and grid sizes lose
            meaning (and overflow near 1e154). */
        static constexpr double kLargestCoordinate = 1e6;
        /** \brief How errors say that something passes kLargestCoordinate. */
        static constexpr const char* kBeyondTheLargestCoordinate =
            "reaches beyond +-1e6 (the largest coordinate a scene may have)";

        Bounds() = default;

        /** \brief Throws ArgumentError unless lo and hi have the same size, lie within
            +-kLargestCoordinate and lo < hi. */
        Bounds(Eigen::VectorXd lo, Eigen::VectorXd hi);

        std::size_t dimension() const { return static_cast<std::size_t>(lo_.size()); }
        const Eigen::VectorXd& lo() const { return lo_; }
        const Eigen::VectorXd& hi() const { return hi_; }
        Eigen::VectorXd extents() const { return hi_ - lo_; }

        /** \brief The longest side: the one isotropic length scale of the scene (normalisation divides by
            it so that distances stay Euclidean). */
        double maxExtent() const { return extents().maxCoeff(); }

        Eigen::VectorXd center() const { return 0.5 * (lo_ + hi_); }

        bool contains(const Eigen::Ref<const Eigen::VectorXd>& q) const;

        /** \brief For \e a inside: the largest t in [0, 1] with a + t (b - a) inside (1 when b is). */
        double exitFraction(const Eigen::Ref<const Eigen::VectorXd>& a,
                            const Eigen::Ref<const Eigen::VectorXd>& b) const;

        /** \brief Throws ArgumentError naming \e what unless q has this dimension, is finite and lies inside.
         */
        void checkPoint(const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& what) const;

        /** \brief The first axis on which \e other's corners differ from these by more than 1e-9 of the
            longest side (the size of the smaller when the dimensions differ), or -1 when they match. */
        int firstDifferingAxis(const Bounds& other) const;

        /** \brief Volume (area in 2D) of the box. */
        double volume() const { return extents().prod(); }

      private:
        Eigen::VectorXd lo_, hi_;
    };

    /** \brief "x,y[,z]" with up to 4 significant decimals, for messages. */
    std::string formatPoint(const Eigen::Ref<const Eigen::VectorXd>& q);
}  // namespace ompl_hnt
