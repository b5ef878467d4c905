#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace ompl_hnt
{
    /** The user's motion validator's latest verdicts within one solve: a guided query asks for some motions
        more than once (the straight motion, a route's entry, the walk's view, its shortcuts, the final
        re-validation), and each is then asked of the validator once. Exact end points, one direction; the
        last kCapacity motions, so a lookup costs a bounded scan and nothing is allocated once warm. */
    class MotionMemo
    {
      public:
        static constexpr std::size_t kCapacity = 64;

        /** Forgets every verdict; \e dimension: the states' (a new one resizes the store). */
        void clear(std::size_t dimension);
        /** The verdict on a -> b, if it is one of the latest. */
        std::optional<bool> find(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
        /** Keeps the verdict on a -> b, in place of the oldest when full. */
        void add(const Eigen::VectorXd& a, const Eigen::VectorXd& b, bool valid);

      private:
        const double* ends(std::size_t slot) const { return ends_.data() + slot * 2 * dimension_; }

        std::size_t dimension_ = 0, size_ = 0, next_ = 0;
        std::vector<double> ends_;  // per slot: a then b
        std::vector<bool> verdicts_;
    };
}  // namespace ompl_hnt
