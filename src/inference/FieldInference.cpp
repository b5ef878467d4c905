#include "ompl_hnt/inference/FieldInference.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "PathRelaxation.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Random.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();

        /** \brief Scales \e v down to at most \e length. */
        Eigen::VectorXd clipped(const Eigen::VectorXd& v, double length)
        {
            const double n = v.norm();
            return n > length ? Eigen::VectorXd(v * (length / n)) : v;
        }
    }  // namespace

    Inference parseInference(const std::string& name)
    {
        if (name == "guided")
            return Inference::Guided;
        if (name == "field")
            return Inference::Field;
        if (name == "mpc")
            return Inference::Mpc;
        if (name == "gradient")
            return Inference::Gradient;
        throw ArgumentError("inference must be guided, field, mpc or gradient, not '" + name + "'");
    }

    std::string inferenceName(Inference inference)
    {
        switch (inference)
        {
            case Inference::Guided:
                return "guided";
            case Inference::Field:
                return "field";
            case Inference::Mpc:
                return "mpc";
            case Inference::Gradient:
                return "gradient";
        }
        return "?";
    }

    void InferenceOptions::check() const
    {
        auto require = [](bool ok, const std::string& what)
        {
            if (!ok)
                throw ArgumentError("inference: " + what);
        };
        require(samples >= 2 && samples <= 4096, "samples must be in [2, 4096]");
        require(horizon >= 1 && horizon <= 64, "horizon must be in [1, 64]");
        require(std::isfinite(step) && step >= 0, "step must be >= 0 (0: automatic)");
        require(std::isfinite(noise) && noise > 0, "noise must be > 0");
        require(std::isfinite(temperature) && temperature > 0, "temperature must be > 0");
        require(patience >= 1, "patience must be >= 1");
        require(rescuePatience >= 1, "rescue_patience must be >= 1");
        require(maxSteps >= 1, "max_steps must be >= 1");
        require(relaxSweeps <= 1000, "relax_sweeps must be in [0, 1000]");
    }

    /** One end of a query that moves: its position, the path behind it and its MPC state. */
    struct FieldInference::Front
    {
        Eigen::VectorXd x;
        std::vector<Eigen::VectorXd> path;
        Eigen::MatrixXd mean;  // d x H, the receding-horizon action plan
        double step = 0;       // this iteration's action length
        double best = kInf;    // lowest T to the target seen since the last reset
        std::size_t sinceBetter = 0;
        double progress = kInf;  // field: the lowest T that beat the one before by a quarter step
        std::size_t sinceProgress = 0;
        SplitMix64 random;
        // This iteration's rollouts: action sequences, whether each stayed free, and where the batch
        // holds their end times.
        std::vector<Eigen::MatrixXd> sequences;
        std::vector<bool> free;
        std::size_t offset = 0;

        Front(const Eigen::VectorXd& start, std::size_t horizon, SplitMix64 rng)
            : x(start), path{start}, mean(Eigen::MatrixXd::Zero(start.size(), horizon)), random(rng)
        {
        }

        void reset()
        {
            mean.setZero();
            best = kInf;
            sinceBetter = 0;
        }

        void moveTo(const Eigen::VectorXd& q)
        {
            x = q;
            path.push_back(q);
        }
    };

    /** The rollout ends (or positions) of every active query, evaluated in one network call. */
    struct Batch
    {
        std::vector<Eigen::VectorXd> a, b;
        Eigen::VectorXd times;
        Eigen::MatrixXd gradients;  // d/da, for gradient descent

        std::size_t add(const Eigen::VectorXd& from, const Eigen::VectorXd& to)
        {
            a.push_back(from);
            b.push_back(to);
            return a.size() - 1;
        }

        void evaluate(const TimeField& field, bool withGradients)
        {
            if (a.empty())
                return;
            const Eigen::Index d = a.front().size(), n = static_cast<Eigen::Index>(a.size());
            Eigen::MatrixXd A(d, n), B(d, n);
            for (Eigen::Index i = 0; i < n; ++i)
            {
                A.col(i) = a[static_cast<std::size_t>(i)];
                B.col(i) = b[static_cast<std::size_t>(i)];
            }
            field.timesAndGradients(A, B, times, withGradients ? &gradients : nullptr, nullptr);
        }
    };

    /** One query: either a guided walk along roadmap subgoals (one front) or two fronts that grow toward
        each other (mpc, gradient, and field, which turns into a guided walk between the fronts where they
        stall). Each iteration is request() (rollouts into the batch) then advance() (read it back). */
    class FieldInference::Run
    {
      public:
        Run(const FieldInference& owner, const Query& query, std::size_t index)
            : owner_(owner), o_(owner.options_), goal_(query.goal)
        {
            const std::size_t h = o_.horizon;
            fronts_.emplace_back(query.start, h, SplitMix64(o_.seed, 2 * index));
            mode_ = o_.inference;
            if (mode_ == Inference::Guided)
                planGuided(query);
            if (mode_ != Inference::Guided)
                fronts_.emplace_back(query.goal, h, SplitMix64(o_.seed, 2 * index + 1));
            rescuable_ = mode_ == Inference::Field;
        }

        bool done() const { return done_; }

        void request(Batch& batch)
        {
            if (done_)
                return;
            if (mode_ == Inference::Guided)
                requestGuided(batch);
            else
                requestBidirectional(batch);
        }

        void advance(const Batch& batch)
        {
            if (done_)
                return;
            if (mode_ == Inference::Guided)
                advanceGuided(batch);
            else
                advanceBidirectional(batch);
        }

        InferenceResult finish()
        {
            if (!result_.reached)
                result_.path = fronts_.front().path;
            return std::move(result_);
        }

        /** Field: neither end's T to the other dropped by a quarter step for rescue_patience steps (MPC that
            circles in a basin still finds tiny gains), or the steps ran out. */
        bool fieldStalled() const
        {
            if (result_.steps >= 2 * o_.maxSteps || stalled_ >= o_.patience)
                return true;
            return std::all_of(fronts_.begin(), fronts_.end(),
                               [&](const Front& f) { return f.sinceProgress >= o_.rescuePatience; });
        }

        /** Field: the roadmap's route from where the start's end stopped to where the goal's end stopped,
            walked as a guided query; the goal's end's path is kept for after it. False without a route. */
        bool rescue()
        {
            if (!owner_.roadmap_)
                return false;
            const Front &a = fronts_[0], &b = fronts_[1];
            std::vector<std::uint32_t> nodes;
            try
            {
                nodes = owner_.roadmap_->route(a.x, b.x);
            }
            catch (const ArgumentError&)
            {
                return false;
            }
            waypoints_ = {a.x};
            for (const auto n : nodes)
                waypoints_.push_back(owner_.roadmap_->centers().col(n));
            waypoints_.push_back(b.x);
            goal_ = b.x;
            tail_.assign(b.path.rbegin() + 1, b.path.rend());
            anchor_ = 0;
            result_.rescues = 1;
            result_.rescuedAt = a.x;
            result_.rescuedTo = b.x;
            fronts_.pop_back();
            fronts_.front().reset();
            mode_ = Inference::Guided;
            return true;
        }

      private:
        bool valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
        {
            return owner_.motionValid_(a, b);
        }

        // A motion inside the free ball around its start needs no further check.
        bool certainlyValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
        {
            return (owner_.clearance_ && (b - a).norm() < owner_.clearance_(a)) || valid(a, b);
        }

        /** Guided: the goal in sight of the start (and no cost but length) is the path; else the route. */
        void planGuided(const Query& query)
        {
            if (!owner_.cost_ && valid(query.start, query.goal))
            {
                waypoints_ = {query.start, query.goal};
                anchor_ = 1;
                return;
            }
            planRoute(query);
        }

        void planRoute(const Query& query)
        {
            try
            {
                const auto nodes = owner_.roadmap_->route(query.start, query.goal);
                waypoints_.push_back(query.start);
                for (const auto n : nodes)
                    waypoints_.push_back(owner_.roadmap_->centers().col(n));
                waypoints_.push_back(query.goal);
            }
            catch (const ArgumentError& e)
            {
                // Without a route the pure field is all there is.
                result_.note = std::string("no roadmap route, planned with mpc: ") + e.what();
                mode_ = Inference::Mpc;
            }
        }

        // ---- guided -------------------------------------------------------------------------------------

        void requestGuided(Batch& batch)
        {
            Front& f = fronts_.front();
            // The anchor (last subgoal in sight) moves forward as far as the view reaches.
            while (anchor_ + 1 < waypoints_.size() && valid(f.x, waypoints_[anchor_ + 1]))
                ++anchor_;
            if (anchor_ + 1 == waypoints_.size())
            {
                if (!f.x.isApprox(goal_, 0.0))
                    f.moveTo(goal_);
                succeed(f.path);
                return;
            }
            if (result_.steps >= o_.maxSteps)
            {
                // Out of MPC steps: the rest of the route is valid, so take it straight.
                for (std::size_t j = anchor_; j < waypoints_.size(); ++j)
                    f.moveTo(waypoints_[j]);
                ++result_.fallbacks;
                succeed(f.path);
                return;
            }
            // Far from the subgoal in sight the straight way there is free and shortest: take it up to the
            // MPC's reach of the subgoal, and leave MPC the corner.
            const Eigen::VectorXd& anchor = waypoints_[anchor_];
            const double reach = static_cast<double>(o_.horizon) * owner_.step_;
            const double distance = (anchor - f.x).norm();
            if (distance > 2 * reach)
            {
                f.moveTo(anchor + (f.x - anchor) * (reach / distance));
                f.reset();
                return requestGuided(batch);
            }
            propose(f, waypoints_[anchor_ + 1], batch);
        }

        void advanceGuided(const Batch& batch)
        {
            Front& f = fronts_.front();
            const Eigen::VectorXd& anchor = waypoints_[anchor_];
            ++result_.steps;
            const auto next = choose(f, batch, [&](const Eigen::VectorXd& q) { return valid(q, anchor); });
            if (!next || f.sinceBetter >= o_.patience)
            {
                // MPC is not getting closer: take the subgoal in sight instead.
                f.moveTo(anchor);
                f.reset();
                ++result_.fallbacks;
                return;
            }
            f.moveTo(*next);
        }

        // ---- bidirectional (mpc, gradient) --------------------------------------------------------------

        void requestBidirectional(Batch& batch)
        {
            Front &a = fronts_[0], &b = fronts_[1];
            if (valid(a.x, b.x))
            {
                std::vector<Eigen::VectorXd> path = a.path;
                path.insert(path.end(), b.path.rbegin(), b.path.rend());
                succeed(path);
                return;
            }
            if (rescuable_ && fieldStalled())
            {
                rescuable_ = false;
                if (rescue())
                    return requestGuided(batch);
            }
            if (result_.steps >= 2 * o_.maxSteps || stalled_ >= o_.patience)
            {
                done_ = true;
                return;
            }
            for (std::size_t i = 0; i < 2; ++i)
            {
                Front& f = fronts_[i];
                const Eigen::VectorXd& target = fronts_[1 - i].x;
                if (mode_ == Inference::Gradient)
                    f.offset = batch.add(f.x, target);
                else
                    propose(f, target, batch);
            }
        }

        void advanceBidirectional(const Batch& batch)
        {
            bool moved = false;
            for (Front& f : fronts_)
            {
                ++result_.steps;
                std::optional<Eigen::VectorXd> next;
                if (mode_ == Inference::Gradient)
                    next = descend(f, batch);
                else
                    next = choose(f, batch, [](const Eigen::VectorXd&) { return true; });
                if (next)
                {
                    f.moveTo(*next);
                    moved = true;
                }
            }
            stalled_ = moved ? 0 : stalled_ + 1;
        }

        // One step down -S^2 grad T (the direction; the length is the step).
        std::optional<Eigen::VectorXd> descend(Front& f, const Batch& batch)
        {
            const Eigen::VectorXd g = batch.gradients.col(static_cast<Eigen::Index>(f.offset));
            if (!(g.norm() > 0))
                return std::nullopt;
            const Eigen::VectorXd next = f.x - owner_.step_ * g.normalized();
            if (!valid(f.x, next))
            {
                ++result_.rejected;
                return std::nullopt;
            }
            return next;
        }

        // ---- MPC ---------------------------------------------------------------------------------------

        /** K action sequences around the front's plan (the plan itself and a straight run at the target
            among them), rolled out with every motion checked; the ends of the free ones go to the batch. */
        void propose(Front& f, const Eigen::VectorXd& target, Batch& batch)
        {
            f.step = owner_.clearance_ ? std::max(owner_.step_, 0.5 * owner_.clearance_(f.x)) : owner_.step_;
            const double step = f.step;
            const Eigen::Index d = f.x.size(), h = static_cast<Eigen::Index>(o_.horizon);
            f.sequences.assign(o_.samples, f.mean);
            f.free.assign(o_.samples, false);
            const Eigen::VectorXd toward = clipped((target - f.x).normalized() * step, step);
            for (std::size_t k = 0; k < o_.samples; ++k)
            {
                Eigen::MatrixXd& u = f.sequences[k];
                for (Eigen::Index t = 0; t < h; ++t)
                {
                    if (k == 1)
                        u.col(t) = toward;
                    else if (k > 1)
                        for (Eigen::Index i = 0; i < d; ++i)
                            u(i, t) += o_.noise * step * f.random.normal();
                    u.col(t) = clipped(u.col(t), step);
                }
            }
            f.offset = batch.a.size();
            for (std::size_t k = 0; k < o_.samples; ++k)
            {
                Eigen::VectorXd p = f.x;
                bool free = true;
                for (Eigen::Index t = 0; t < h && free; ++t)
                {
                    const Eigen::VectorXd q = p + f.sequences[k].col(t);
                    free = certainlyValid(p, q);
                    p = q;
                }
                f.free[k] = free;
                result_.rejected += !free;
                batch.add(free ? p : f.x, target);  // a placeholder keeps offsets simple
            }
        }

        /** The softmax-weighted plan's first action (or the best rollout's, when that is not free or not
            \e acceptable); nothing when no rollout stayed free. Updates the plan and the progress count. */
        template <typename Acceptable>
        std::optional<Eigen::VectorXd> choose(Front& f, const Batch& batch, const Acceptable& acceptable)
        {
            double lowest = kInf;
            std::size_t best = 0;
            for (std::size_t k = 0; k < o_.samples; ++k)
            {
                const double c = batch.times[static_cast<Eigen::Index>(f.offset + k)];
                if (f.free[k] && c < lowest)
                {
                    lowest = c;
                    best = k;
                }
            }
            if (!std::isfinite(lowest))
            {
                f.reset();
                f.sinceBetter = o_.patience;
                return std::nullopt;
            }
            const double lambda = o_.temperature * f.step;
            Eigen::MatrixXd plan = Eigen::MatrixXd::Zero(f.mean.rows(), f.mean.cols());
            double total = 0;
            for (std::size_t k = 0; k < o_.samples; ++k)
                if (f.free[k])
                {
                    const double w =
                        std::exp(-(batch.times[static_cast<Eigen::Index>(f.offset + k)] - lowest) / lambda);
                    plan += w * f.sequences[k];
                    total += w;
                }
            plan /= total;
            if (lowest < f.best - 1e-3 * f.step)
            {
                f.best = lowest;
                f.sinceBetter = 0;
            }
            else
                ++f.sinceBetter;
            if (lowest < f.progress - 0.25 * f.step)
            {
                f.progress = lowest;
                f.sinceProgress = 0;
            }
            else
                ++f.sinceProgress;

            std::optional<Eigen::VectorXd> next;
            const Eigen::VectorXd blended = f.x + clipped(plan.col(0), f.step);
            if (certainlyValid(f.x, blended) && acceptable(blended))
                next = blended;
            else
            {
                const Eigen::VectorXd direct = f.x + f.sequences[best].col(0);
                if (acceptable(direct))
                {
                    next = direct;
                    plan = f.sequences[best];
                }
            }
            const Eigen::Index h = plan.cols();
            f.mean.leftCols(h - 1) = plan.rightCols(h - 1);
            f.mean.col(h - 1) = plan.col(h - 1);
            return next;
        }

        void succeed(std::vector<Eigen::VectorXd> path)
        {
            path.insert(path.end(), tail_.begin(), tail_.end());
            result_.path = o_.shortcut ? shortcut(std::move(path)) : std::move(path);
            result_.reached = true;
            done_ = true;
        }

        /** Greedy: from each kept state, the farthest of the next states in straight sight whose straight
            motion costs no more than the path between (always, when the cost is length). */
        std::vector<Eigen::VectorXd> shortcut(std::vector<Eigen::VectorXd> path) const
        {
            constexpr std::size_t kWindow = 48;
            std::vector<double> along(path.size(), 0.0);  // the path's cost from its start
            if (owner_.cost_)
                for (std::size_t k = 1; k < path.size(); ++k)
                    along[k] = along[k - 1] + owner_.cost_(path[k - 1], path[k]);
            auto cheaper = [&](std::size_t i, std::size_t j) {
                return !owner_.cost_ ||
                       owner_.cost_(path[i], path[j]) <= along[j] - along[i] + 1e-12 * along[j];
            };
            std::vector<Eigen::VectorXd> out{path.front()};
            std::size_t i = 0;
            while (i + 1 < path.size())
            {
                std::size_t j = std::min(path.size() - 1, i + kWindow);
                while (j > i + 1 && !(valid(path[i], path[j]) && cheaper(i, j)))
                    --j;
                out.push_back(path[j]);
                i = j;
            }
            return out;
        }

        const FieldInference& owner_;
        const InferenceOptions& o_;
        Eigen::VectorXd goal_;
        Inference mode_;
        std::vector<Front> fronts_;
        std::vector<Eigen::VectorXd> waypoints_;  // guided: start, route centres, goal
        std::vector<Eigen::VectorXd> tail_;       // field, rescued: the goal's end's path, after the walk
        bool rescuable_ = false;
        std::size_t anchor_ = 0;
        std::size_t stalled_ = 0;
        bool done_ = false;
        InferenceResult result_;
    };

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
        std::vector<Run> runs;
        runs.reserve(queries.size());
        for (std::size_t i = 0; i < queries.size(); ++i)
        {
            const Query& q = queries[i];
            if (q.start.size() != static_cast<Eigen::Index>(field_->dimension()) ||
                q.goal.size() != static_cast<Eigen::Index>(field_->dimension()))
                throw ArgumentError("field inference: query " + std::to_string(i) + " is not " +
                                    std::to_string(field_->dimension()) + "-D");
            runs.emplace_back(*this, q, i);
        }
        const bool gradients = options_.inference == Inference::Gradient;
        while (!stop())
        {
            Batch batch;
            for (Run& r : runs)
                r.request(batch);
            if (std::all_of(runs.begin(), runs.end(), [](const Run& r) { return r.done(); }))
                break;
            batch.evaluate(*field_, gradients);
            for (Run& r : runs)
                r.advance(batch);
        }
        std::vector<InferenceResult> results;
        for (Run& r : runs)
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
        return relaxPath(std::move(path), valid, cost_, relaxation, stop);
    }
}  // namespace ompl_hnt
