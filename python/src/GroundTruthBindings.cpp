#include "Arrays.h"
#include "Bindings.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"

namespace ompl_hnt::python
{
    namespace
    {
        py::object fmm(const PyScene& s, const ArrayLike& goalObject, const ArrayLike& queryObject,
                       int resolution, bool gradient)
        {
            const auto& scene = s.scene;
            if (scene->dimension() > 3)
                throw ArgumentError("fmm: fast marching needs a grid of the C-space, 2D or 3D only, not " +
                                    std::to_string(scene->dimension()) + "D");
            const PointArray goal(goalObject, scene->dimension(), "goal");
            if (!goal.single())
                throw ArgumentError("fmm: goal must be one point, a (" + std::to_string(scene->dimension()) +
                                    ",) array");
            const PointArray query(queryObject, scene->dimension(), "query");
            if (resolution < 0)
                throw ArgumentError("fmm: resolution must be >= 0 (0: the default for the scene)");
            scene->checkFreeState(goal.columns().col(0), "goal");
            Eigen::VectorXd times(static_cast<Eigen::Index>(query.count()));
            Eigen::MatrixXd gradients(static_cast<Eigen::Index>(scene->dimension()), times.size());
            {
                py::gil_scoped_release release;
                const SpeedField speed(scene);
                const FastMarching marching(speed, resolution ? resolution : defaultFmmResolution(*scene));
                const TimeGrid grid = *marching.solve(goal.columns().col(0));
                const auto q = query.columns();
                for (Eigen::Index i = 0; i < times.size(); ++i)
                {
                    times[i] = grid.time(q.col(i));
                    if (gradient)
                        gradients.col(i) = grid.gradient(q.col(i));
                }
            }
            py::object t = query.single() ? py::object(py::cast(times[0])) : py::object(toArray(times));
            if (!gradient)
                return t;
            return py::make_tuple(t, toPointArray(gradients, query.single()));
        }
    }  // namespace

    void bindGroundTruth(py::module_& m)
    {
        m.def("fmm", &fmm, py::arg("scene"), py::arg("goal"), py::arg("query"), py::kw_only(),
              py::arg("resolution") = 0, py::arg("gradient") = false,
              R"(Ground truth: the travel time from each query point to goal under the speed field S*, by fast
marching on a grid (2D and 3D scenes), as ompl-hnt fmm computes it.

goal: a (d,) free point. query: an (N, d) array (or one point).
resolution: grid nodes along the longest side (0: the scene's default).
Returns an (N,) array (inf where the goal cannot be reached), or (T, grad T) with gradient=True.)");
    }
}  // namespace ompl_hnt::python
