#include "QueryRun.h"

#include <algorithm>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/inference/PathShortcut.h"

namespace ompl_hnt
{
    namespace
    {
        /// Subgoals past the next one in sight that the view tries (a long route's far end is out of sight).
        constexpr std::size_t kLookAhead = 8;
    }  // namespace

    QueryRun::QueryRun(const InferenceContext& context, const Query& query, std::size_t index)
        : context_(context), o_(context.options), goal_(query.goal)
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

    void QueryRun::request(RolloutBatch& batch)
    {
        if (done_)
            return;
        if (mode_ == Inference::Guided)
            requestGuided(batch);
        else
            requestBidirectional(batch);
    }

    void QueryRun::advance(const RolloutBatch& batch)
    {
        if (done_)
            return;
        if (mode_ == Inference::Guided)
            advanceGuided(batch);
        else
            advanceBidirectional(batch);
    }

    InferenceResult QueryRun::finish()
    {
        if (!result_.reached)
            result_.path = fronts_.front().path;
        return std::move(result_);
    }

    void QueryRun::planGuided(const Query& query)
    {
        if (!context_.cost && context_.valid(query.start, query.goal))
        {
            waypoints_ = {query.start, query.goal};
            anchor_ = 1;
            return;
        }
        planRoute(query);
    }

    void QueryRun::planRoute(const Query& query)
    {
        try
        {
            const auto nodes = context_.roadmap->route(query.start, query.goal);
            waypoints_.push_back(query.start);
            for (const auto n : nodes)
                waypoints_.push_back(context_.roadmap->centers().col(n));
            waypoints_.push_back(query.goal);
        }
        catch (const ArgumentError& e)
        {
            // Without a route the pure field is all there is, unless the caller has a search of its own.
            result_.note = std::string(o_.mpcWithoutRoute ? "no roadmap route, planned with mpc: "
                                                          : "no roadmap route: ") +
                           e.what();
            mode_ = Inference::Mpc;
            done_ = !o_.mpcWithoutRoute;
        }
    }

    bool QueryRun::fieldStalled() const
    {
        // MPC that circles in a basin still finds tiny gains: progress is counted by quarter steps.
        if (result_.steps >= 2 * o_.maxSteps || stalled_ >= o_.patience)
            return true;
        return std::all_of(fronts_.begin(), fronts_.end(),
                           [&](const Front& f) { return f.sinceProgress >= o_.rescuePatience; });
    }

    bool QueryRun::rescue()
    {
        if (!context_.roadmap)
            return false;
        const Front &a = fronts_[0], &b = fronts_[1];
        std::vector<std::uint32_t> nodes;
        try
        {
            nodes = context_.roadmap->route(a.x, b.x);
        }
        catch (const ArgumentError&)
        {
            return false;
        }
        waypoints_ = {a.x};
        for (const auto n : nodes)
            waypoints_.push_back(context_.roadmap->centers().col(n));
        waypoints_.push_back(b.x);
        goal_ = b.x;
        tail_.assign(b.path.rbegin() + 1, b.path.rend());  // the goal's end's path is kept for after it
        anchor_ = 0;
        result_.rescues = 1;
        result_.rescuedAt = a.x;
        result_.rescuedTo = b.x;
        fronts_.pop_back();
        fronts_.front().reset();
        mode_ = Inference::Guided;
        return true;
    }

    // ---- guided -----------------------------------------------------------------------------------------

    void QueryRun::advanceAnchor(const Eigen::VectorXd& x)
    {
        // A check that passes costs the motion's whole length, one that fails rarely more than a batch: once
        // the next subgoal is in sight, the view is tried from the route's far end back. From the anchor
        // itself the next one is taken to be in sight (the roadmap joined them) until nothing farther is.
        const std::size_t next = anchor_ + 1;
        const bool atAnchor = x.isApprox(waypoints_[anchor_], 0.0);
        if (next == waypoints_.size() || !(atAnchor || context_.valid(x, waypoints_[next])))
            return;
        std::size_t far = std::min(waypoints_.size() - 1, next + kLookAhead);
        while (far > next && !context_.valid(x, waypoints_[far]))
            --far;
        if (far > next || !atAnchor || context_.valid(x, waypoints_[next]))
            anchor_ = far;
    }

    void QueryRun::requestGuided(RolloutBatch& batch)
    {
        Front& f = fronts_.front();
        advanceAnchor(f.x);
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
        const double reach = static_cast<double>(o_.horizon) * context_.step;
        const double distance = (anchor - f.x).norm();
        if (distance > 2 * reach)
        {
            f.moveTo(anchor + (f.x - anchor) * (reach / distance));
            f.reset();
            return requestGuided(batch);
        }
        propose(f, waypoints_[anchor_ + 1], batch, context_, result_.rejected);
    }

    void QueryRun::advanceGuided(const RolloutBatch& batch)
    {
        Front& f = fronts_.front();
        const Eigen::VectorXd& anchor = waypoints_[anchor_];
        ++result_.steps;
        const auto next =
            choose(f, batch, context_, [&](const Eigen::VectorXd& q) { return context_.valid(q, anchor); });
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

    // ---- bidirectional (mpc, gradient, field) -----------------------------------------------------------

    void QueryRun::requestBidirectional(RolloutBatch& batch)
    {
        Front &a = fronts_[0], &b = fronts_[1];
        if (context_.valid(a.x, b.x))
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
        // No front moved for `patience` steps: this query ends (mpc, gradient, and field without a rescue).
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
                propose(f, target, batch, context_, result_.rejected);
        }
    }

    void QueryRun::advanceBidirectional(const RolloutBatch& batch)
    {
        bool moved = false;
        for (Front& f : fronts_)
        {
            ++result_.steps;
            const std::optional<Eigen::VectorXd> next =
                mode_ == Inference::Gradient
                    ? descend(f, batch, context_, result_.rejected)
                    : choose(f, batch, context_, [](const Eigen::VectorXd&) { return true; });
            if (next)
            {
                f.moveTo(*next);
                moved = true;
            }
        }
        stalled_ = moved ? 0 : stalled_ + 1;
    }

    void QueryRun::succeed(std::vector<Eigen::VectorXd> path)
    {
        path.insert(path.end(), tail_.begin(), tail_.end());
        result_.path = o_.shortcut ? shortcutPath(path, context_.motionValid, context_.cost, kShortcutWindow)
                                   : std::move(path);
        result_.reached = true;
        done_ = true;
    }
}  // namespace ompl_hnt
