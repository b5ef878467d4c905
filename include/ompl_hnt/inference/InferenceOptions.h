#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_hnt
{
    /** \brief How a path is read from a time field.
        - \c Guided (default): the straight motion when the goal is in sight of the start and the cost is
          length; else the roadmap's quickest route as a chain of sphere subgoals, entered and left by the
          nodes nearest its ends in sight. The walk goes straight toward the furthest subgoal in sight (up
          to 8 past the next; that segment is known free) until within the MPC's reach of it, then MPC on T
          steers toward the first subgoal not yet in sight while the one in sight stays visible; when T
          stops improving it falls back to that subgoal, so the route itself is the worst case.
        - \c Field: the field carries the plan: MPC on T from both ends toward each other, as \c Mpc; where it
          stalls (neither end's T to the other improved for \c rescuePatience steps, or the steps ran out)
          the roadmap rescues it, its route joining the two ends where they stopped, walked as \c Guided.
        - \c Mpc: the paper's inference, MPC on T from both ends toward each other (no roadmap).
        - \c Gradient: bidirectional descent along -S^2 grad T, as in NTFields (no roadmap). */
    enum class Inference
    {
        Guided,
        Field,
        Mpc,
        Gradient
    };

    /** \brief "guided", "field", "mpc" or "gradient"; throws ArgumentError otherwise. */
    Inference parseInference(const std::string& name);
    std::string inferenceName(Inference inference);

    /** \brief Knobs of FieldInference, the HNTFields planner's parameters; their ranges and meanings are
        inferenceParameters(). Lengths are in world units. */
    struct InferenceOptions
    {
        Inference inference = Inference::Guided;
        std::size_t samples = 8;
        std::size_t horizon = 3;
        double step = 0;  ///< 0: 1.5% of the scene's longest side
        double noise = 0.6;
        double temperature = 0.3;
        std::size_t patience = 2;
        std::size_t rescuePatience = 10;
        std::size_t maxSteps = 5000;  ///< fronts on big maps need thousands (experiments/: mpc_steps)
        bool shortcut = true;
        std::size_t relaxSweeps = 40;
        std::uint64_t seed = 1;  ///< of the MPC's action noise: the same seed, the same paths
        /// Guided: a query whose ends the roadmap joins to no common component is walked by MPC on T alone;
        /// false: it fails at once (for a caller with a complete search of its own; not a planner parameter)
        bool mpcWithoutRoute = true;

        /** \brief Throws ArgumentError naming the first value outside its parameter's range. */
        void check() const;
    };

    /** \brief One numeric or boolean knob of InferenceOptions as a planner parameter: its declareParam
        name, the closed range of values check() accepts, and what it means (the README's table). */
    struct InferenceParameter
    {
        const char* name;
        double low, increment, high;  ///< a boolean is 0, 1, 1
        bool integer;                 ///< an unsigned or boolean value
        const char* meaning;
        double (*value)(const InferenceOptions&);

        /** \brief OMPL's range string: "low:increment:high", or "0,1" for a boolean. */
        std::string range() const;
        bool isBoolean() const { return integer && low == 0 && high == 1; }
    };

    /** \brief The one table of the inference knobs (all but the mode, \c inference, and the seed), in the
       order the planner declares them: it feeds HNTFields' declareParam ranges, InferenceOptions::check() and
       the README's parameter table (a test holds the README to it). */
    const std::vector<InferenceParameter>& inferenceParameters();

    /** \brief The entry named \e name; throws ArgumentError when there is none. */
    const InferenceParameter& inferenceParameter(const std::string& name);
}  // namespace ompl_hnt
