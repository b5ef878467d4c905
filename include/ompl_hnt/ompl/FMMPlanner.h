#pragma once

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <memory>
#include <optional>

#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/field/SpeedField.h"

namespace ompl_hnt
{
    /** \brief The "FMM" planner: fast marching of the travel time under S* from the goal over a regular
        grid, then descent along -grad T from the start (with a discrete steepest-neighbour fallback where
        interpolation flattens out). Every step is checked with the space's motion validator, so an exact
        solution is always collision-free. The speed grid is built in setup(); the time field is cached per
        goal, so repeated queries to one goal are cheap.

        Parameters: \c resolution (grid cells along the longest side). */
    class FMMPlanner : public ompl::base::Planner
    {
      public:
        FMMPlanner(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const SpeedField> field,
                   int resolution = 256);
        ~FMMPlanner() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
        void setup() override;
        void clear() override;
        void getPlannerData(ompl::base::PlannerData& data) const override;

        /** \brief Grid cells along the longest side of the scene (16 to 2048); resets the grid. */
        void setResolution(int resolution);
        /** \brief Grid cells along the longest side of the scene. */
        int getResolution() const { return resolution_; }

        /** \brief The time field of the last solve (for pictures and tests); empty before. */
        const std::optional<TimeGrid>& timeGrid() const { return times_; }

      private:
        /** \brief Follows -grad T from \e start; the points of a valid path, ending at the goal when reached.
         */
        std::vector<Eigen::VectorXd> descend(const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                             const ompl::base::PlannerTerminationCondition& ptc) const;
        bool motionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

        std::shared_ptr<const SpeedField> field_;
        int resolution_;
        std::optional<FastMarching> marching_;
        std::optional<TimeGrid> times_;
        std::shared_ptr<ompl::geometric::PathGeometric>
            lastPath_;  ///< owns the states getPlannerData() shows
    };
}  // namespace ompl_hnt
