#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <pybind11/stl.h>

#include "Arrays.h"
#include "Bindings.h"
#include "HNTFieldsFromOptions.h"
#include "Interrupt.h"
#include "Measures.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/TravelTimeObjective.h"

namespace ompl_hnt::python
{
    namespace
    {
        namespace ob = ompl::base;

        /** One planned path and how it was found. */
        struct PyPath
        {
            Eigen::MatrixXd states;  // d x n
            bool solved = false, exact = false;
            std::string status;
            double seconds = 0, length = 0, travelTime = 0;
            std::size_t mpcSteps = 0, fallbacks = 0, rescues = 0;
        };

        PyPath pathOf(const std::vector<Eigen::VectorXd>& states, const SpeedField& speed,
                      std::size_t dimension)
        {
            PyPath p;
            p.states.resize(static_cast<Eigen::Index>(dimension), static_cast<Eigen::Index>(states.size()));
            for (std::size_t i = 0; i < states.size(); ++i)
                p.states.col(static_cast<Eigen::Index>(i)) = states[i];
            p.length = cli::pathLength(states);
            for (std::size_t i = 1; i < states.size(); ++i)
                p.travelTime += speed.segmentTime(states[i - 1], states[i]);
            return p;
        }

        /** Stops planning after \e seconds, or at Ctrl-C. */
        ob::PlannerTerminationCondition interruptibleWithin(double seconds, Interrupt& interrupt)
        {
            return ob::plannerOrTerminationCondition(
                ob::timedPlannerTerminationCondition(seconds),
                ob::PlannerTerminationCondition([&interrupt] { return interrupt.requested(); }));
        }

        /** The "param=value" settings of plan()'s keywords, values written as OMPL's ParamSet reads them. */
        std::vector<std::string> settingsOf(const py::kwargs& parameters)
        {
            std::vector<std::string> settings;
            for (const auto& [key, value] : parameters)
            {
                std::string text = py::isinstance<py::bool_>(value)    ? (value.cast<bool>() ? "1" : "0")
                                   : py::isinstance<py::float_>(value) ? std::string(py::repr(value))
                                                                       : std::string(py::str(value));
                settings.push_back(std::string(py::str(key)) + "=" + text);
            }
            return settings;
        }

        /** An HNTFields planner on the model's field and roadmap for \e si, its parameters set, set up. */
        std::shared_ptr<HNTFields> plannerFor(const PyModel& m, const ob::SpaceInformationPtr& si,
                                              const py::kwargs& parameters, const std::string& function)
        {
            auto planner = std::make_shared<HNTFields>(si, m.loaded.field, m.loaded.roadmap);
            cli::setPlannerParameters(*planner, settingsOf(parameters), function);
            cli::setUpOrThrow(*planner);
            return planner;
        }

        ob::OptimizationObjectivePtr objectiveFor(const PyModel& m, const ob::SpaceInformationPtr& si,
                                                  const std::string& objective)
        {
            if (objective == "length")
                return std::make_shared<ob::PathLengthOptimizationObjective>(si);
            if (objective == "time")
                return std::make_shared<TravelTimeObjective>(si, m.loaded.speed, m.loaded.field);
            throw ArgumentError("plan: objective '" + objective +
                                "': expected None, 'length' or 'time' "
                                "(the travel time under the speed field)");
        }

        Eigen::VectorXd onePoint(const ArrayLike& object, const PyModel& m, const std::string& name)
        {
            const PointArray p(object, m.loaded.scene->dimension(), name);
            if (!p.single())
                throw ArgumentError("plan: " + name + " must be one point, a (" +
                                    std::to_string(m.loaded.scene->dimension()) +
                                    ",) array (plan_batch() plans many)");
            return p.columns().col(0);
        }

        PyPath plan(const PyModel& m, const ArrayLike& startObject, const ArrayLike& goalObject,
                    double timeLimit, const std::optional<std::string>& objective,
                    const py::kwargs& parameters)
        {
            const Eigen::VectorXd start = onePoint(startObject, m, "start"),
                                  goal = onePoint(goalObject, m, "goal");
            const auto& scene = m.loaded.scene;
            scene->checkFreeState(start, "start");
            scene->checkFreeState(goal, "goal");
            if (!(timeLimit > 0) || !std::isfinite(timeLimit))
                throw ArgumentError("plan: time_limit must be a finite number of seconds > 0");
            const ob::SpaceInformationPtr si = makeSpaceInformation(scene);
            const auto planner = plannerFor(m, si, parameters, "plan");
            ompl::geometric::SimpleSetup ss(si);
            ob::ScopedState<> s(si), g(si);
            vectorToState(start, s.get());
            vectorToState(goal, g.get());
            ss.setStartAndGoalStates(s, g);
            if (objective)
                ss.setOptimizationObjective(objectiveFor(m, si, *objective));
            ss.setPlanner(planner);
            ob::PlannerStatus status;
            Interrupt interrupt;
            {
                py::gil_scoped_release release;
                status = ss.solve(interruptibleWithin(timeLimit, interrupt));
            }
            interrupt.rethrow();
            std::vector<Eigen::VectorXd> states;
            if (ss.haveSolutionPath())
                for (std::size_t i = 0; i < ss.getSolutionPath().getStateCount(); ++i)
                    states.push_back(stateToVector(ss.getSolutionPath().getState(i), scene->dimension()));
            PyPath p = pathOf(states, *m.loaded.speed, scene->dimension());
            p.solved = bool(status);
            p.exact = status == ob::PlannerStatus::EXACT_SOLUTION;
            p.status = cli::statusText(*planner, status);
            p.seconds = ss.getLastPlanComputationTime();
            ob::PlannerData data(si);
            planner->getPlannerData(data);
            p.mpcSteps = std::stoul(data.properties["mpc steps INTEGER"]);
            p.fallbacks = std::stoul(data.properties["fallbacks INTEGER"]);
            p.rescues = std::stoul(data.properties["rescues INTEGER"]);
            return p;
        }

        std::vector<PyPath> planBatch(const PyModel& m, const ArrayLike& startObjects,
                                      const ArrayLike& goalObjects, double timeLimit,
                                      const py::kwargs& parameters)
        {
            const auto& scene = m.loaded.scene;
            const PointArray a(startObjects, scene->dimension(), "starts"),
                b(goalObjects, scene->dimension(), "goals");
            const auto [A, B] = repeatToPair(a, b);
            std::vector<Query> queries;
            for (Eigen::Index i = 0; i < A.cols(); ++i)
            {
                scene->checkFreeState(A.col(i), "start " + std::to_string(i));
                scene->checkFreeState(B.col(i), "goal " + std::to_string(i));
                queries.push_back({A.col(i), B.col(i)});
            }
            if (!(timeLimit > 0) || !std::isfinite(timeLimit))
                throw ArgumentError("plan_batch: time_limit must be a finite number of seconds > 0");
            const auto planner = plannerFor(m, makeSpaceInformation(scene), parameters, "plan_batch");
            std::vector<InferenceResult> results;
            const auto begin = std::chrono::steady_clock::now();
            Interrupt interrupt;
            {
                py::gil_scoped_release release;
                results = planner->planBatch(queries, interruptibleWithin(timeLimit, interrupt));
            }
            interrupt.rethrow();
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            std::vector<PyPath> paths;
            for (const InferenceResult& r : results)
            {
                PyPath p = pathOf(r.path, *m.loaded.speed, scene->dimension());
                p.solved = p.exact = r.reached;
                p.status = r.reached ? "Exact solution" : "Timeout";
                p.seconds = seconds / static_cast<double>(results.size());
                p.mpcSteps = r.steps;
                p.fallbacks = r.fallbacks;
                p.rescues = r.rescues;
                paths.push_back(std::move(p));
            }
            return paths;
        }
    }  // namespace

    void bindPlanning(py::module_& m)
    {
        py::class_<PyPath>(m, "Path", "A planned path and how it was found.")
            .def_property_readonly(
                "states", [](const PyPath& p) { return toPointArray(p.states); },
                "The path's states, an (n, d) array from start to goal (empty when nothing was found).")
            .def_readonly("solved", &PyPath::solved, "Whether a path was found (exact or approximate).")
            .def_readonly("exact", &PyPath::exact, "Whether it reaches the goal.")
            .def_readonly(
                "status", &PyPath::status,
                "OMPL's planner status, as a string; 'Infeasible' where the planner proved that no path "
                "exists (start and goal in separate pieces of a map's free space).")
            .def_readonly("time", &PyPath::seconds,
                          "Seconds of planning (plan_batch: the batch's time over its queries).")
            .def_readonly("length", &PyPath::length, "The path's length in C-space units.")
            .def_readonly("travel_time", &PyPath::travelTime, "Its travel time under the speed field.")
            .def_readonly("mpc_steps", &PyPath::mpcSteps, "MPC or gradient steps taken.")
            .def_readonly("fallbacks", &PyPath::fallbacks,
                          "Times a subgoal was taken straight, or (plan) OMPL's sampling fallback ran.")
            .def_readonly("rescues", &PyPath::rescues, "1 when the roadmap finished what the field began.")
            .def("__len__", [](const PyPath& p) { return p.states.cols(); })
            .def("__repr__",
                 [](const PyPath& p)
                 {
                     return "<ompl_hnt.Path: " + p.status + ", " + std::to_string(p.states.cols()) +
                            " states, length " + std::to_string(p.length) + ">";
                 });

        m.def("plan", &plan, py::arg("model"), py::arg("start"), py::arg("goal"), py::kw_only(),
              py::arg("time_limit") = 10.0, py::arg("objective") = py::none(),
              R"(Plans from start to goal with the HNTFields planner on the model, in an OMPL SimpleSetup on
the model's scene (as ompl-hnt plan does).

start, goal: (d,) arrays, free configurations.
time_limit: seconds.
objective: None (none, as ompl-hnt plan: the planner's path as it finds and shortcuts it), or the problem's
    objective, which the planner then improves for (anytime=True): 'length' (what MoveIt sets) or 'time'
    (the travel time under the speed field).
**parameters: HNTFields' parameters by name, as ompl-hnt plan --set takes them: inference='guided' (the
    default; 'field', 'mpc', 'gradient'), samples=, horizon=, step=, seed=, fallback=, ...
Returns a Path. The GIL is released while planning; Ctrl-C stops it and raises KeyboardInterrupt.)");
        m.def(
            "plan_batch", &planBatch, py::arg("model"), py::arg("starts"), py::arg("goals"), py::kw_only(),
            py::arg("time_limit") = 10.0,
            R"(Plans many queries at once (HNTFields.planBatch: one network call per MPC step for all of them).

starts, goals: (N, d) arrays (one point pairs with all of the other).
time_limit: seconds for the whole batch.
**parameters: as plan()'s.
Returns a list of N Paths.)");
    }
}  // namespace ompl_hnt::python
