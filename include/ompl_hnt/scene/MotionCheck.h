#pragma once

#include <algorithm>
#include <string>

namespace ompl_hnt
{
    /** \brief How a straight motion between two states is checked.

        Exact (the default): certified free steps (sphere tracing on the robot's clearance), so a motion
        that passes can never step over an obstacle. Discrete: the states at a resolution along it, as
        OMPL's DiscreteMotionValidator does (and MoveIt by default): the resolution is a fraction of the
        space's maximum extent (the diagonal of its bounds, as RealVectorStateSpace::getMaximumExtent()),
        the motion a -> b is split into ceil(|b - a| / (resolution * extent)) segments and each of their
        end states must be valid. Faster, and blind to obstacles thinner than a step. Or discrete at a fixed
        number of states per unit of C-space distance (VAMP's 32 for its arms), whatever the bounds. */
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

        /** \brief The discrete check with \e states per unit of C-space distance (segments of 1 / states);
            throws ArgumentError unless 1 <= states <= 1e6. */
        static MotionCheck statesPerUnit(double states);

        /** \brief "exact", "discrete", "discrete:RESOLUTION" or "discrete/STATES_PER_UNIT"; throws
            ArgumentError naming \e option (say, "--motion-check") on anything else or on a resolution
            outside (0, 1] or a number of states outside [1, 1e6]. */
        static MotionCheck parse(const std::string& text, const std::string& option);

        bool isDiscrete() const { return resolution_ > 0 || statesPerUnit_ > 0; }

        /** \brief The discrete check's longest segment in a space of maximum extent \e extent; 0 for the
            exact check. */
        double longestSegment(double extent) const
        {
            return statesPerUnit_ > 0 ? 1.0 / statesPerUnit_ : resolution_ * extent;
        }

        /** \brief The discrete check's resolution (a fraction of \e extent, as OMPL's
            setStateValidityCheckingResolution takes it); 0 for the exact check. */
        double resolution(double extent) const
        {
            if (statesPerUnit_ > 0)
                return extent > 0 ? std::min(1.0, 1.0 / (statesPerUnit_ * extent)) : 1.0;
            return resolution_;
        }

        /** \brief "exact", "discrete:RESOLUTION" or "discrete/STATES_PER_UNIT", as parse() reads it. */
        std::string name() const;

      private:
        MotionCheck(double resolution, double statesPerUnit)
            : resolution_(resolution), statesPerUnit_(statesPerUnit)
        {
        }

        double resolution_ = 0;
        double statesPerUnit_ = 0;
    };
}  // namespace ompl_hnt
