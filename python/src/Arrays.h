#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>

// numpy arrays of points in and out: an (N, d) C-ordered float64 array is a d x N column-major Eigen matrix,
// so both directions share memory and no point is copied one by one.
namespace ompl_hnt::python
{
    namespace py = pybind11;

    /** An argument that PointArray reads (an ndarray, a list of lists, ...): any object, named in signatures
        as numpy's ArrayLike so that help() reads well. */
    struct ArrayLike
    {
        py::object object;
    };

    /** Points given as an (N, d) array (or one point as (d,)), checked and held as float64. */
    class PointArray
    {
      public:
        /** Throws ValueError naming \e name unless \e object is a real (float or integer) array of shape (N,
           d) or (d,) with d = \e dimension. */
        PointArray(const py::handle& object, std::size_t dimension, const std::string& name);
        PointArray(const ArrayLike& given, std::size_t dimension, const std::string& name)
            : PointArray(given.object, dimension, name)
        {
        }

        /** The points as the columns of a d x N matrix. */
        Eigen::Map<const Eigen::MatrixXd> columns() const;
        std::size_t count() const { return count_; }
        /** Whether one point was given as a (d,) array (results are then scalars or (d,) arrays). */
        bool single() const { return single_; }

      private:
        py::array_t<double, py::array::c_style> data_;
        std::size_t dimension_, count_;
        bool single_;
    };

    /** \e a and \e b as the same number of columns: one point against N is repeated N times (else the
        arrays' own memory is used); throws ArgumentError when the counts differ otherwise. */
    std::pair<Eigen::MatrixXd, Eigen::MatrixXd> repeatToPair(const PointArray& a, const PointArray& b);

    /** \e f(A, B) on the columns of \e a and \e b paired up (see repeatToPair()), without copying equal
        counts. */
    template <typename F>
    auto forPairs(const PointArray& a, const PointArray& b, const F& f)
    {
        if (a.count() == b.count())
            return f(a.columns(), b.columns());
        const auto [A, B] = repeatToPair(a, b);
        return f(A, B);
    }

    /** A (N,) float64 array of \e values. */
    py::array_t<double> toArray(const Eigen::VectorXd& values);

    /** The columns of \e points (d x N) as an (N, d) float64 array; as (d,) when \e single. */
    py::array_t<double> toPointArray(const Eigen::MatrixXd& points, bool single = false);
}  // namespace ompl_hnt::python

namespace pybind11::detail
{
    template <>
    struct type_caster<ompl_hnt::python::ArrayLike>
    {
        PYBIND11_TYPE_CASTER(ompl_hnt::python::ArrayLike, const_name("numpy.typing.ArrayLike"));

        bool load(handle source, bool)
        {
            value.object = reinterpret_borrow<object>(source);
            return true;
        }
    };
}  // namespace pybind11::detail
