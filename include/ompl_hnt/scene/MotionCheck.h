#pragma once

#include <string>

namespace ompl_hnt
{
    /** \brief How a straight motion between two states is checked.

        Exact (the default): certified free steps (sphere tracing on the robot's clearance), so a motion
        that passes can never step over an obstacle. Discrete: the states at a resolution along it, as
        OMPL's DiscreteMotionValidator does (and MoveIt by default): the resolution is a fraction of the
        space's maximum extent (the diagonal of its bounds, as RealVectorStateSpace::getMaximumExtent()),
        the motion a -> b is split into ceil(|b - a| / (resolution * extent)) segments and each of their
        end states must be valid. Faster, and blind to obstacles thinner than a step. */
    class MotionCheck
    {
      public:
        /** \brief OMPL's default state validity checking resolution. */
        static constexpr double kDefaultResolution = 0.01;

        /** \brief The exact check. */
        MotionCheck() = default;

        static MotionCheck exact() { return MotionCheck(); }

        /** \brief The discrete check at \e resolution; throws ArgumentError unless 0 < resolution <= 1. */
        static MotionCheck discrete(double resolution = kDefaultResolution);

        /** \brief "exact", "discrete" or "discrete:RESOLUTION"; throws ArgumentError naming \e option (say,
            "--motion-check") on anything else or on a resolution outside (0, 1]. */
        static MotionCheck parse(const std::string& text, const std::string& option);

        bool isDiscrete() const { return resolution_ > 0; }

        /** \brief The discrete check's resolution; 0 for the exact check. */
        double resolution() const { return resolution_; }

        /** \brief "exact" or "discrete:RESOLUTION", as parse() reads it. */
        std::string name() const;

      private:
        explicit MotionCheck(double resolution) : resolution_(resolution) {}

        double resolution_ = 0;
    };
}  // namespace ompl_hnt
