#pragma once

#include <ompl/base/StateSampler.h>
#include <ompl/base/ValidStateSampler.h>
#include <memory>

#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    /** \brief An OMPL StateSampler drawing from the free spheres of a SphereRoadmap: a sphere with
        probability proportional to r^d, a uniform point in it, kept with probability 1/(number of spheres
        holding it), so that samples are uniform over the union of the spheres (clipped to the bounds).
        A share \e uniformShare of draws comes from the space's default sampler instead, which keeps
        planners probabilistically complete. One sampler per planner; the roadmap is shared and const. */
    class RoadmapSphereSampler : public ompl::base::StateSampler
    {
      public:
        RoadmapSphereSampler(const ompl::base::StateSpace* space,
                             std::shared_ptr<const SphereRoadmap> roadmap, double uniformShare = 0.1);

        void sampleUniform(ompl::base::State* state) override;
        /** \brief Uniform over the spheres' union within \e distance of \e near (default sampler when no
           sphere reaches there). */
        void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                               double distance) override;
        /** \brief A Gaussian around \e mean, redrawn (a few times) until it falls inside a sphere. */
        void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

        /** \brief One draw uniform over the union of the spheres. */
        Eigen::VectorXd sampleUnion();

      private:
        std::uint32_t drawSphere(const std::vector<std::uint32_t>& among,
                                 const std::vector<double>& cumulative);
        Eigen::VectorXd drawInBall(std::uint32_t sphere);
        bool keep(const Eigen::VectorXd& q);

        std::shared_ptr<const SphereRoadmap> roadmap_;
        double uniformShare_;
        std::vector<std::uint32_t> all_;
        std::vector<double> cumulative_;
        ompl::base::StateSamplerPtr fallback_;
    };

    /** \brief The sphere sampler as a ValidStateSampler (what PRM and friends use): sphere draws are valid
        by construction; uniform draws are checked. */
    class RoadmapValidStateSampler : public ompl::base::ValidStateSampler
    {
      public:
        RoadmapValidStateSampler(const ompl::base::SpaceInformation* si,
                                 std::shared_ptr<const SphereRoadmap> roadmap, double uniformShare = 0.1);
        bool sample(ompl::base::State* state) override;
        bool sampleNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;

      private:
        RoadmapSphereSampler sampler_;
    };

    /** \brief For StateSpace::setStateSamplerAllocator. */
    ompl::base::StateSamplerAllocator roadmapSphereSamplerAllocator(
        std::shared_ptr<const SphereRoadmap> roadmap, double uniformShare = 0.1);

    /** \brief For SpaceInformation::setValidStateSamplerAllocator. */
    ompl::base::ValidStateSamplerAllocator roadmapValidStateSamplerAllocator(
        std::shared_ptr<const SphereRoadmap> roadmap, double uniformShare = 0.1);
}  // namespace ompl_hnt
