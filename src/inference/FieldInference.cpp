#include "ompl_hnt/inference/FieldInference.h"

#include <algorithm>

#include "PathRelaxation.h"
#include "QueryRun.h"
#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    FieldInference::FieldInference(std::shared_ptr<const TimeField> field,
                                   std::shared_ptr<const SphereRoadmap> roadmap, MotionCheck motionValid,
                                   InferenceOptions options, Clearance clearance, MotionCost cost)
        : field_(std::move(field)),
          roadmap_(std::move(roadmap)),
          motionValid_(std::move(motionValid)),
          clearance_(std::move(clearance)),
          cost_(std::move(cost)),
          options_(options)
    {
        if (!field_)
            throw ArgumentError("field inference: no time field");
        options_.check();
        if (options_.inference == Inference::Guided && !roadmap_)
            throw ArgumentError(
                "field inference: guided inference needs the roadmap the model was trained on");
        if (roadmap_ && roadmap_->dimension() != field_->dimension())
            throw ArgumentError("field inference: the roadmap is " + std::to_string(roadmap_->dimension()) +
                                "-D but the time field is " + std::to_string(field_->dimension()) + "-D");
        step_ = options_.step > 0 ? options_.step : 0.015 * field_->model().scale();
    }

    std::vector<InferenceResult> FieldInference::plan(const std::vector<Query>& queries,
                                                      const Stop& stop) const
    {
        const InferenceContext context{options_, roadmap_.get(), motionValid_, clearance_, cost_, step_};
        std::vector<QueryRun> runs;
        runs.reserve(queries.size());
        for (std::size_t i = 0; i < queries.size(); ++i)
        {
            const Query& q = queries[i];
            if (q.start.size() != static_cast<Eigen::Index>(field_->dimension()) ||
                q.goal.size() != static_cast<Eigen::Index>(field_->dimension()))
                throw ArgumentError("field inference: query " + std::to_string(i) + " is not " +
                                    std::to_string(field_->dimension()) + "-D");
            runs.emplace_back(context, q, i);
        }
        const bool gradients = options_.inference == Inference::Gradient;
        while (!stop())
        {
            RolloutBatch batch;
            for (QueryRun& r : runs)
                r.request(batch);
            if (std::all_of(runs.begin(), runs.end(), [](const QueryRun& r) { return r.done(); }))
                break;
            batch.evaluate(*field_, gradients);
            for (QueryRun& r : runs)
                r.advance(batch);
        }
        std::vector<InferenceResult> results;
        for (QueryRun& r : runs)
            results.push_back(r.finish());
        if (cost_ && options_.relaxSweeps > 0)
            for (InferenceResult& r : results)
                if (r.reached)
                    r.path = relaxed(std::move(r.path), stop);
        return results;
    }

    std::vector<Eigen::VectorXd> FieldInference::relaxed(std::vector<Eigen::VectorXd> path,
                                                         const Stop& stop) const
    {
        RelaxationOptions relaxation;
        relaxation.spacing = 2 * step_;
        relaxation.step = step_;
        relaxation.sweeps = options_.relaxSweeps;
        relaxation.seed = options_.seed;
        auto valid = [this](const Eigen::VectorXd& a, const Eigen::VectorXd& b)
        { return (clearance_ && (b - a).norm() < clearance_(a)) || motionValid_(a, b); };
        path = relaxPath(std::move(path), valid, cost_, relaxation, stop);
        // The relaxed path is dense (states two steps apart) and nearly optimal: a wide window would pay
        // for many long motions' costs (integrals under travel time) that rarely pay. Passes of the
        // narrowest window drop every other redundant state each, for about the cost of one pass.
        for (std::size_t before = 0; path.size() != before;)
        {
            before = path.size();
            path = shortcutPath(path, valid, cost_, 2);
        }
        return path;
    }
}  // namespace ompl_hnt
