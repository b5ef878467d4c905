#include "ompl_hnt/robot/Robot.h"

namespace ompl_hnt
{
    namespace
    {
        Eigen::Map<const Eigen::VectorXd> row(const double* states, std::size_t i, std::size_t dimension)
        {
            return {states + i * dimension, static_cast<Eigen::Index>(dimension)};
        }
    }  // namespace

    std::size_t Robot::firstNotFree(const CollisionWorld& world, const double* states, std::size_t count,
                                    bool inOrder) const
    {
        (void)inOrder;
        for (std::size_t i = 0; i < count; ++i)
            if (!isFree(world, row(states, i, dimension())))
                return i;
        return count;
    }

    void Robot::freeStepsAt(const CollisionWorld& world, const double* states, std::size_t count,
                            const Eigen::Ref<const Eigen::VectorXd>& direction, double* steps) const
    {
        for (std::size_t i = 0; i < count; ++i)
            steps[i] = freeStepAt(world, row(states, i, dimension()), direction);
    }

    void Robot::obstacleClearances(const CollisionWorld& world, const double* states, std::size_t count,
                                   double cap, double* distances) const
    {
        for (std::size_t i = 0; i < count; ++i)
            distances[i] = obstacleClearance(world, row(states, i, dimension()), nullptr, cap);
    }
}  // namespace ompl_hnt
