#include "ompl_hnt/inference/InferenceOptions.h"

#include <cmath>
#include <cstdio>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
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

    namespace
    {
        std::string number(double v)
        {
            char text[32];
            std::snprintf(text, sizeof text, "%.10g", v);
            return text;
        }

        template <typename T>
        constexpr double asDouble(T v)
        {
            return static_cast<double>(v);
        }
    }  // namespace

    std::string InferenceParameter::range() const
    {
        if (isBoolean())
            return "0,1";
        return number(low) + ":" + number(increment) + ":" + number(high);
    }

    const std::vector<InferenceParameter>& inferenceParameters()
    {
        using O = const InferenceOptions&;
        static const std::vector<InferenceParameter> table{
            {"samples", 2, 1, 4096, true, "K, the action sequences sampled per MPC step",
             [](O o) { return asDouble(o.samples); }},
            {"horizon", 1, 1, 64, true, "H, the actions per sampled sequence",
             [](O o) { return asDouble(o.horizon); }},
            {"step", 0, 0.001, 1e6, false,
             "the longest action, in world units (0: 1.5 % of the longest side)", [](O o) { return o.step; }},
            {"noise", 0.01, 0.01, 10, false, "the standard deviation of the action noise, in steps",
             [](O o) { return o.noise; }},
            {"temperature", 0.001, 0.01, 100, false,
             "the softmax temperature that weighs the rollouts, in steps", [](O o) { return o.temperature; }},
            {"patience", 1, 1, 1000, true,
             "MPC steps without a better T before guided inference takes its subgoal straight; in field, mpc "
             "and gradient inference, steps in which no front moved before the query ends (field: is "
             "rescued)",
             [](O o) { return asDouble(o.patience); }},
            {"rescue_patience", 1, 1, 1000, true,
             "field: steps in which neither end's T to the other dropped by a quarter step before the "
             "roadmap "
             "rescues the query",
             [](O o) { return asDouble(o.rescuePatience); }},
            {"max_steps", 1, 1, 100000, true, "MPC (or gradient) steps per query and front before it fails",
             [](O o) { return asDouble(o.maxSteps); }},
            {"shortcut", 0, 1, 1, true,
             "whether the final path is shortcut greedily along valid straight motions",
             [](O o) { return o.shortcut ? 1.0 : 0.0; }},
            {"relax_sweeps", 0, 1, 1000, true,
             "under an objective other than length whose costs add up (TravelTimeObjective, any state cost "
             "integral), passes of the elastic band that moves a reached path's states where its cost drops "
             "(0: off)",
             [](O o) { return asDouble(o.relaxSweeps); }},
        };
        return table;
    }

    const InferenceParameter& inferenceParameter(const std::string& name)
    {
        for (const InferenceParameter& p : inferenceParameters())
            if (name == p.name)
                return p;
        throw ArgumentError("inference: no parameter '" + name + "'");
    }

    void InferenceOptions::check() const
    {
        for (const InferenceParameter& p : inferenceParameters())
        {
            const double v = p.value(*this);
            if (!(v >= p.low && v <= p.high))  // NaN fails too
                throw ArgumentError("inference: " + std::string(p.name) + " must be in [" + number(p.low) +
                                    ", " + number(p.high) + "], not " + number(v));
        }
    }
}  // namespace ompl_hnt
