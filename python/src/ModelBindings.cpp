#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>

#include "Arrays.h"
#include "Bindings.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/train/Pipeline.h"

namespace ompl_hnt::python
{
    namespace
    {
        PyModel loadModel(const std::string& path, const PyScene& scene, const std::string& roadmap,
                          bool allowOtherScene)
        {
            ModelLoadOptions options;
            options.roadmapPath = roadmap;
            options.allowOtherScene = allowOtherScene;
            py::gil_scoped_release release;
            return {ompl_hnt::loadModel(scene.scene, path, options), {}};
        }

        void save(const PyModel& m, const std::string& path)
        {
            if (!m.loaded.roadmap)
                throw ArgumentError("Model.save: this model has no roadmap to save beside it");
            TrainedField trained;
            trained.model = m.loaded.field->model();
            trained.roadmap = m.loaded.roadmap;
            py::gil_scoped_release release;
            saveModel(trained, path);
        }

        py::object time(const PyModel& m, const ArrayLike& starts, const ArrayLike& goals)
        {
            const std::size_t d = m.loaded.field->dimension();
            const PointArray a(starts, d, "starts"), b(goals, d, "goals");
            Eigen::VectorXd T;
            {
                py::gil_scoped_release release;
                T = forPairs(a, b, [&](const auto& A, const auto& B) { return m.loaded.field->times(A, B); });
            }
            if (a.single() && b.single())
                return py::cast(T[0]);
            return toArray(T);
        }

        py::tuple timeAndGradient(const PyModel& m, const ArrayLike& starts, const ArrayLike& goals)
        {
            const std::size_t d = m.loaded.field->dimension();
            const PointArray a(starts, d, "starts"), b(goals, d, "goals");
            Eigen::VectorXd T;
            Eigen::MatrixXd gradA, gradB;
            {
                py::gil_scoped_release release;
                forPairs(a, b,
                         [&](const auto& A, const auto& B)
                         { return m.loaded.field->timesAndGradients(A, B, T, &gradA, &gradB); });
            }
            const bool single = a.single() && b.single();
            return py::make_tuple(single ? py::object(py::cast(T[0])) : py::object(toArray(T)),
                                  toPointArray(gradA, single), toPointArray(gradB, single));
        }

        py::object speed(const PyModel& m, const ArrayLike& points, bool gradient)
        {
            const PointArray q(points, m.loaded.field->dimension(), "q");
            Eigen::VectorXd speeds;
            Eigen::MatrixXd gradients;
            {
                py::gil_scoped_release release;
                m.loaded.speed->evaluate(q.columns(), speeds, gradient ? &gradients : nullptr);
            }
            py::object s = q.single() ? py::object(py::cast(speeds[0])) : py::object(toArray(speeds));
            if (!gradient)
                return s;
            return py::make_tuple(s, toPointArray(gradients, q.single()));
        }

        /** Seconds per TimeField::times() call on the pairs, timed in C++ over \e repeats calls (the median):
            what model.time() costs without Python, for benchmarks/python_overhead.py. */
        double timeInCpp(const PyModel& m, const ArrayLike& starts, const ArrayLike& goals,
                         std::size_t repeats)
        {
            const std::size_t d = m.loaded.field->dimension();
            const PointArray a(starts, d, "starts"), b(goals, d, "goals");
            if (a.count() != b.count() || repeats == 0)
                throw ArgumentError("_time_in_cpp: as many starts as goals, and repeats > 0");
            py::gil_scoped_release release;
            const Eigen::MatrixXd A = a.columns(), B = b.columns();  // what a C++ caller holds
            std::vector<double> seconds(repeats);
            for (double& s : seconds)
            {
                const auto begin = std::chrono::steady_clock::now();
                const Eigen::VectorXd T = m.loaded.field->times(A, B);
                s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            }
            std::nth_element(seconds.begin(), seconds.begin() + repeats / 2, seconds.end());
            return seconds[repeats / 2];
        }

        py::object report(const PyModel& m)
        {
            if (m.report.stopReason.empty())
                return py::none();  // a loaded model: its file keeps no report
            py::dict r;
            r["epochs"] = m.report.epochs;
            r["steps"] = m.report.steps;
            r["seconds"] = m.report.seconds;
            r["step_ms"] = m.report.stepMilliseconds;
            r["final_loss"] = m.report.finalLoss;
            r["stop_reason"] = m.report.stopReason;
            r["rollbacks"] = m.report.rollbacks;
            return std::move(r);
        }

        py::array_t<std::uint32_t> edges(const SphereRoadmap& roadmap)
        {
            py::array_t<std::uint32_t> out(
                {static_cast<py::ssize_t>(roadmap.edges().size()), py::ssize_t(2)});
            auto e = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < roadmap.edges().size(); ++i)
            {
                e(i, 0) = roadmap.edges()[i].a;
                e(i, 1) = roadmap.edges()[i].b;
            }
            return out;
        }

        Eigen::VectorXd edgeTimes(const SphereRoadmap& roadmap)
        {
            Eigen::VectorXd t(static_cast<Eigen::Index>(roadmap.edges().size()));
            for (std::size_t i = 0; i < roadmap.edges().size(); ++i)
                t[static_cast<Eigen::Index>(i)] = roadmap.edges()[i].time;
            return t;
        }

        void bindRoadmap(py::module_& m)
        {
            py::class_<PyRoadmap>(
                m, "Roadmap",
                "A model's sphere roadmap: free balls (nodes with radii) joined by edges whose "
                "travel times bound the field in training and guide the planner.")
                .def_property_readonly(
                    "nodes", [](const PyRoadmap& r) { return toPointArray(r.roadmap->centers()); },
                    "The spheres' centres, an (N, d) array.")
                .def_property_readonly(
                    "radii", [](const PyRoadmap& r) { return toArray(r.roadmap->radii()); },
                    "The spheres' radii, an (N,) array (C-space units).")
                .def_property_readonly(
                    "edges", [](const PyRoadmap& r) { return edges(*r.roadmap); },
                    "The edges as an (E, 2) array of node indices.")
                .def_property_readonly(
                    "edge_times", [](const PyRoadmap& r) { return toArray(edgeTimes(*r.roadmap)); },
                    "Each edge's travel time under the speed field, an (E,) array.")
                .def_property_readonly(
                    "components",
                    [](const PyRoadmap& r)
                    {
                        const auto& c = r.roadmap->components();
                        return py::array_t<int>(static_cast<py::ssize_t>(c.size()), c.data());
                    },
                    "Each node's connected component, an (N,) int array.")
                .def_property_readonly(
                    "component_count", [](const PyRoadmap& r) { return r.roadmap->componentCount(); },
                    "How many connected components the roadmap has.")
                .def("__len__", [](const PyRoadmap& r) { return r.roadmap->size(); })
                .def("__repr__",
                     [](const PyRoadmap& r)
                     {
                         return "<ompl_hnt.Roadmap: " + std::to_string(r.roadmap->size()) + " nodes, " +
                                std::to_string(r.roadmap->edges().size()) + " edges, " +
                                std::to_string(r.roadmap->componentCount()) + " component(s)>";
                     });
        }
    }  // namespace

    void bindModel(py::module_& m)
    {
        bindRoadmap(m);
        py::class_<PyModel>(
            m, "Model",
            "A trained time field T(start, goal) with its scene, speed field and roadmap: made "
            "by train() or load_model(); plan() plans with it.")
            .def_static("load", &loadModel, py::arg("path"), py::arg("scene"), py::kw_only(),
                        py::arg("roadmap") = "", py::arg("allow_other_scene") = false,
                        "load_model(): the model file and the roadmap beside it, checked against scene.")
            .def("save", &save, py::arg("path"),
                 "Writes the model to path (.hnt) and its roadmap beside it (.hntr), each atomically, as "
                 "ompl-hnt train does.")
            .def("time", &time, py::arg("starts"), py::arg("goals"),
                 R"(The learned travel time T(start, goal) of each pair, in one batched call.

starts, goals: (N, d) arrays (or one point, (d,)); one point pairs with every point of the other.
Returns an (N,) array (a float when both are single points).)")
            .def("time_and_gradient", &timeAndGradient, py::arg("starts"), py::arg("goals"),
                 R"(T(start, goal) and its gradients in both ends, in one batched call.

Returns (T, dT_dstart, dT_dgoal): an (N,) array and two (N, d) arrays (a float and (d,) arrays for single
points). The gradients are the network's analytic derivatives.)")
            .def("speed", &speed, py::arg("q"), py::kw_only(), py::arg("gradient") = false,
                 R"(The speed field S*(q) = clip(d(q) / d_max, d_min / d_max, 1) the model was trained with.

q: an (N, d) array (or one point). Returns an (N,) array, or (S, dS_dq) with gradient=True.)")
            .def_property_readonly(
                "scene", [](const PyModel& mo) { return PyScene{mo.loaded.scene}; }, "The model's scene.")
            .def_property_readonly(
                "dimension", [](const PyModel& mo) { return mo.loaded.field->dimension(); },
                "d: the dimension of the field's ends.")
            .def_property_readonly(
                "roadmap",
                [](const PyModel& mo)
                { return mo.loaded.roadmap ? py::cast(PyRoadmap{mo.loaded.roadmap}) : py::none(); },
                "The model's Roadmap (None when it has none).")
            .def_property_readonly("report", &report,
                                   "How the training went (epochs, steps, seconds, step_ms, final_loss, "
                                   "stop_reason, rollbacks); None for a loaded model.")
            .def_property_readonly(
                "scene_matches", [](const PyModel& mo) { return mo.loaded.sceneMatches; },
                "False when allow_other_scene let a model of another scene through.")
            .def("__repr__",
                 [](const PyModel& mo)
                 {
                     return "<ompl_hnt.Model of '" + mo.loaded.scene->name() + "', " +
                            std::to_string(mo.loaded.field->dimension()) + "-dimensional>";
                 });
        m.def("_time_in_cpp", &timeInCpp, py::arg("model"), py::arg("starts"), py::arg("goals"),
              py::arg("repeats"),
              "Benchmark tooling: the median seconds of Model.time()'s C++ call alone over repeats calls.");
        m.def("load_model", &loadModel, py::arg("path"), py::arg("scene"), py::kw_only(),
              py::arg("roadmap") = "", py::arg("allow_other_scene") = false,
              R"(Loads a model file (.hnt) and the roadmap saved beside it (.hntr) for scene.

roadmap: another roadmap file to guide the planner (checked against the scene); '': the one beside the model,
    which must be the one saved with it.
Raises FileError when a file is unreadable or malformed, when the model's bounds differ from the scene's, or
when it was trained for another scene (its fingerprint differs) unless allow_other_scene=True.)");
    }
}  // namespace ompl_hnt::python
