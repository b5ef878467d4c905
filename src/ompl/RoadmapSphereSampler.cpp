#include "ompl_hnt/ompl/RoadmapSphereSampler.h"

#include <ompl/base/SpaceInformation.h>
#include <algorithm>
#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    namespace
    {
        std::vector<double> cumulativeVolumes(const SphereRoadmap& roadmap,
                                              const std::vector<std::uint32_t>& spheres)
        {
            std::vector<double> cumulative;
            double sum = 0;
            for (std::uint32_t i : spheres)
                cumulative.push_back(sum +=
                                     std::pow(roadmap.radii()[i], static_cast<double>(roadmap.dimension())));
            return cumulative;
        }

        constexpr int kTries = 100;
    }  // namespace

    RoadmapSphereSampler::RoadmapSphereSampler(const ob::StateSpace* space,
                                               std::shared_ptr<const SphereRoadmap> roadmap,
                                               double uniformShare)
        : ob::StateSampler(space),
          roadmap_(std::move(roadmap)),
          uniformShare_(uniformShare),
          fallback_(space->allocDefaultStateSampler())
    {
        if (!roadmap_)
            throw ArgumentError("roadmap sphere sampler: no roadmap");
        if (!(uniformShare >= 0 && uniformShare <= 1))
            throw ArgumentError("roadmap sphere sampler: uniformShare must be in [0, 1]");
        if (space->getDimension() != roadmap_->dimension())
            throw ArgumentError("roadmap sphere sampler: space has dimension " +
                                std::to_string(space->getDimension()) + ", the roadmap " +
                                std::to_string(roadmap_->dimension()));
        for (std::uint32_t i = 0; i < roadmap_->size(); ++i)
            all_.push_back(i);
        cumulative_ = cumulativeVolumes(*roadmap_, all_);
    }

    std::uint32_t RoadmapSphereSampler::drawSphere(const std::vector<std::uint32_t>& among,
                                                   const std::vector<double>& cumulative)
    {
        const double u = rng_.uniform01() * cumulative.back();
        const auto k = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) -
                                                cumulative.begin());
        return among[std::min(k, among.size() - 1)];
    }

    Eigen::VectorXd RoadmapSphereSampler::drawInBall(std::uint32_t sphere)
    {
        const auto d = static_cast<Eigen::Index>(roadmap_->dimension());
        Eigen::VectorXd dir(d);
        do
        {
            for (Eigen::Index k = 0; k < d; ++k)
                dir[k] = rng_.gaussian01();
        } while (dir.norm() == 0);
        const double r = roadmap_->radii()[sphere] * std::pow(rng_.uniform01(), 1.0 / static_cast<double>(d));
        return roadmap_->centers().col(sphere) + dir.normalized() * r;
    }

    bool RoadmapSphereSampler::keep(const Eigen::VectorXd& q)
    {
        // A point in m spheres is proposed m times as often; keeping it with probability 1/m evens that out.
        if (!roadmap_->field().scene().bounds().contains(q))
            return false;
        const int m = roadmap_->index().countContaining(q);
        return m > 0 && rng_.uniform01() * m < 1.0;
    }

    Eigen::VectorXd RoadmapSphereSampler::sampleUnion()
    {
        while (true)
        {
            const Eigen::VectorXd q = drawInBall(drawSphere(all_, cumulative_));
            if (keep(q))
                return q;
        }
    }

    void RoadmapSphereSampler::sampleUniform(ob::State* state)
    {
        if (rng_.uniform01() < uniformShare_)
            return fallback_->sampleUniform(state);
        vectorToState(sampleUnion(), state);
    }

    void RoadmapSphereSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance)
    {
        const Eigen::VectorXd centre = stateToVector(near, roadmap_->dimension());
        std::vector<std::uint32_t> reaching;
        for (std::uint32_t i = 0; i < roadmap_->size(); ++i)
            if ((roadmap_->centers().col(i) - centre).norm() < roadmap_->radii()[i] + distance)
                reaching.push_back(i);
        if (!reaching.empty() && rng_.uniform01() >= uniformShare_)
        {
            const std::vector<double> cumulative = cumulativeVolumes(*roadmap_, reaching);
            for (int t = 0; t < kTries; ++t)
            {
                const Eigen::VectorXd q = drawInBall(drawSphere(reaching, cumulative));
                if ((q - centre).norm() <= distance && keep(q))
                    return vectorToState(q, state);
            }
        }
        fallback_->sampleUniformNear(state, near, distance);
    }

    void RoadmapSphereSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stdDev)
    {
        if (rng_.uniform01() >= uniformShare_)
            for (int t = 0; t < kTries; ++t)
            {
                fallback_->sampleGaussian(state, mean, stdDev);
                if (roadmap_->index().contains(stateToVector(state, roadmap_->dimension())))
                    return;
            }
        fallback_->sampleGaussian(state, mean, stdDev);
    }

    RoadmapValidStateSampler::RoadmapValidStateSampler(const ob::SpaceInformation* si,
                                                       std::shared_ptr<const SphereRoadmap> roadmap,
                                                       double uniformShare)
        : ob::ValidStateSampler(si), sampler_(si->getStateSpace().get(), std::move(roadmap), uniformShare)
    {
        name_ = "roadmap_sphere";
    }

    bool RoadmapValidStateSampler::sample(ob::State* state)
    {
        for (unsigned int t = 0; t < attempts_; ++t)
        {
            sampler_.sampleUniform(state);
            if (si_->isValid(state))
                return true;
        }
        return false;
    }

    bool RoadmapValidStateSampler::sampleNear(ob::State* state, const ob::State* near, double distance)
    {
        for (unsigned int t = 0; t < attempts_; ++t)
        {
            sampler_.sampleUniformNear(state, near, distance);
            if (si_->isValid(state))
                return true;
        }
        return false;
    }

    ob::StateSamplerAllocator roadmapSphereSamplerAllocator(std::shared_ptr<const SphereRoadmap> roadmap,
                                                            double uniformShare)
    {
        return [roadmap, uniformShare](const ob::StateSpace* space)
        { return std::make_shared<RoadmapSphereSampler>(space, roadmap, uniformShare); };
    }

    ob::ValidStateSamplerAllocator roadmapValidStateSamplerAllocator(
        std::shared_ptr<const SphereRoadmap> roadmap, double uniformShare)
    {
        return [roadmap, uniformShare](const ob::SpaceInformation* si)
        { return std::make_shared<RoadmapValidStateSampler>(si, roadmap, uniformShare); };
    }
}  // namespace ompl_hnt
