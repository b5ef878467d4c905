#include <pybind11/stl.h>

#include "Arrays.h"
#include "Bindings.h"
#include "CommonOptions.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt::python
{
    namespace
    {
        PyScene loadScene(const std::string& spec, const std::string& robot, const std::string& srdf,
                          double radius, const std::string& motionCheck, bool sphereModel)
        {
            cli::RobotArguments arguments;
            arguments.urdf = robot;
            arguments.srdf = srdf;
            arguments.pointRadius = radius;
            arguments.sphereModel = sphereModel;
            if (!srdf.empty() && robot.empty())
                throw ArgumentError("load_scene: srdf= needs robot= (the URDF it describes)");
            py::gil_scoped_release release;
            return {cli::loadCliScene(spec, arguments, motionCheck, "motion_check")};
        }

        /** \e f of every point, as an (N,) array (a scalar for one point), computed without the GIL. */
        template <typename Value, typename F>
        py::object perPoint(const PyScene& s, const ArrayLike& points, const F& f)
        {
            const PointArray q(points, s.scene->dimension(), "q");
            py::array_t<Value> values(static_cast<py::ssize_t>(q.count()));
            Value* out = values.mutable_data();
            {
                py::gil_scoped_release release;
                const auto columns = q.columns();
                for (std::size_t i = 0; i < q.count(); ++i)
                    out[i] = f(columns.col(static_cast<Eigen::Index>(i)));
            }
            if (q.single())
                return py::cast(out[0]);
            return std::move(values);
        }

        py::array_t<double> bounds(const Scene& scene)
        {
            Eigen::MatrixXd b(2, scene.dimension());  // column i: lo_i, hi_i, so rows of (d, 2) in C order
            b.row(0) = scene.bounds().lo().transpose();
            b.row(1) = scene.bounds().hi().transpose();
            return toPointArray(b);
        }

        py::array_t<double> sampleFree(const PyScene& s, std::size_t n, std::uint64_t seed)
        {
            Eigen::MatrixXd points(s.scene->dimension(), static_cast<Eigen::Index>(n));
            {
                py::gil_scoped_release release;
                FreeStateSampler sampler(s.scene, seed);
                for (std::size_t i = 0; i < n; ++i)
                    points.col(static_cast<Eigen::Index>(i)) = sampler.sample();
            }
            return toPointArray(points);
        }

        std::vector<std::string> jointNames(const Scene& scene)
        {
            const auto* arm = dynamic_cast<const UrdfRobot*>(&scene.robot());
            return arm ? arm->jointNames() : std::vector<std::string>{};
        }
    }  // namespace

    void bindScene(py::module_& m)
    {
        py::class_<PyScene>(
            m, "Scene",
            "A scene: the configuration space's bounds, its obstacles and the robot. Immutable; "
            "made by load_scene().")
            .def_property_readonly(
                "name", [](const PyScene& s) { return s.scene->name(); }, "The scene's name (its spec).")
            .def_property_readonly(
                "dimension", [](const PyScene& s) { return s.scene->dimension(); },
                "d: the configuration space's dimension (2 or 3 for a point robot, the joints of an arm).")
            .def_property_readonly(
                "bounds", [](const PyScene& s) { return bounds(*s.scene); },
                "The bounds as a (d, 2) array: row i is [low, high] of coordinate i (an arm's joint limits).")
            .def_property_readonly(
                "fingerprint", [](const PyScene& s) { return s.scene->fingerprint(); },
                "The scene's fingerprint (bounds, obstacles, robot), which a model records to recognise it.")
            .def_property_readonly(
                "joint_names", [](const PyScene& s) { return jointNames(*s.scene); },
                "An arm's active joints in the order of the coordinates; empty for a point robot.")
            .def_property_readonly(
                "motion_check", [](const PyScene& s) { return s.scene->motionCheck().name(); },
                "How motions are checked: 'exact' or a discrete check.")
            .def(
                "is_valid",
                [](const PyScene& s, const ArrayLike& q)
                { return perPoint<bool>(s, q, [&](const auto& p) { return s.scene->isValid(p); }); },
                py::arg("q"),
                "Whether each configuration is valid (inside the bounds, finite, free of collision).\n\n"
                "q: an (N, d) array (or one point, (d,)). Returns an (N,) bool array (a bool for one point).")
            .def(
                "clearance",
                [](const PyScene& s, const ArrayLike& q)
                { return perPoint<double>(s, q, [&](const auto& p) { return s.scene->clearance(p); }); },
                py::arg("q"),
                "The robot's clearance at each configuration: its distance to the obstacles (and, for an "
                "arm, between its own links), negative in collision.\n\n"
                "q: an (N, d) array (or one point, (d,)). Returns an (N,) float array (a float for one "
                "point).")
            .def("sample_free", &sampleFree, py::arg("n"), py::arg("seed") = 1,
                 "n free configurations drawn uniformly (rejection), as an (n, d) array; the same seed gives "
                 "the same ones.")
            .def(
                "save", [](const PyScene& s, const std::string& path) { saveSceneFile(*s.scene, path); },
                py::arg("path"), py::call_guard<py::gil_scoped_release>(),
                "Writes the scene as a JSON scene file (ompl-hnt info --out), one obstacle a line, to edit "
                "it as text: only a point robot among boxes, spheres and cylinders (a generated scene, a "
                "map's rectangles). load_scene(path) reads it back with the same fingerprint.")
            .def("__repr__",
                 [](const PyScene& s)
                 {
                     return "<ompl_hnt.Scene '" + s.scene->name() + "', " +
                            std::to_string(s.scene->dimension()) + "-dimensional>";
                 });

        m.def("load_scene", &loadScene, py::arg("spec"), py::kw_only(), py::arg("robot") = "",
              py::arg("srdf") = "", py::arg("radius") = 0.0, py::arg("motion_check") = "exact",
              py::arg("sphere_model") = true,
              R"(Loads a scene, as the ompl-hnt program's SCENE argument.

spec: a Moving AI map (.map), a JSON scene (.json), an SDFormat world (.sdf, .world), a generator string
    ('gen:rooms2d?rows=3&cols=3&seed=1'); with robot=, the obstacles around the arm: a MoveIt planning-scene
    YAML, a 3D JSON scene, an SDF file, or 'none'.
robot: a URDF file: the configuration space is then its active joints within their limits.
srdf: the robot's SRDF (disabled collision pairs, a planar base), with robot=.
radius: the point robot's radius in a map or SDF scene.
motion_check: 'exact', 'discrete', 'discrete:RESOLUTION' or 'discrete/STATES_PER_UNIT'.
sphere_model: check a URDF whose collision geometry is spheres in closed form (False: through FCL).

Raises FileError (an OSError naming the file and line) for an unreadable or malformed file and
ArgumentError (a ValueError) for a bad value.)");
    }
}  // namespace ompl_hnt::python
