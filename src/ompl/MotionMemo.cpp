#include "MotionMemo.h"

#include <algorithm>

namespace ompl_hnt
{
    void MotionMemo::clear(std::size_t dimension)
    {
        dimension_ = dimension;
        ends_.resize(kCapacity * 2 * dimension);
        verdicts_.resize(kCapacity);
        size_ = next_ = 0;
    }

    std::optional<bool> MotionMemo::find(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
    {
        const std::size_t d = dimension_;
        if (static_cast<std::size_t>(a.size()) != d || static_cast<std::size_t>(b.size()) != d)
            return std::nullopt;
        for (std::size_t slot = 0; slot < size_; ++slot)
        {
            const double* e = ends(slot);
            if (std::equal(a.data(), a.data() + d, e) && std::equal(b.data(), b.data() + d, e + d))
                return verdicts_[slot];
        }
        return std::nullopt;
    }

    void MotionMemo::add(const Eigen::VectorXd& a, const Eigen::VectorXd& b, bool valid)
    {
        const std::size_t d = dimension_;
        if (static_cast<std::size_t>(a.size()) != d || static_cast<std::size_t>(b.size()) != d || d == 0)
            return;
        double* e = ends_.data() + next_ * 2 * d;
        std::copy(a.data(), a.data() + d, e);
        std::copy(b.data(), b.data() + d, e + d);
        verdicts_[next_] = valid;
        next_ = (next_ + 1) % kCapacity;
        size_ = std::min(size_ + 1, kCapacity);
    }
}  // namespace ompl_hnt
