#include "Arrays.h"

#include <cstring>

#include "ompl_hnt/Error.h"

namespace ompl_hnt::python
{
    namespace
    {
        std::string shapeText(const py::array& a)
        {
            std::string text = "(";
            for (py::ssize_t i = 0; i < a.ndim(); ++i)
                text += (i ? ", " : "") + std::to_string(a.shape(i));
            return text + (a.ndim() == 1 ? ",)" : ")");
        }
    }  // namespace

    PointArray::PointArray(const py::handle& object, std::size_t dimension, const std::string& name)
        : dimension_(dimension)
    {
        const py::array given = object.is_none() ? py::array() : py::array::ensure(object);
        if (object.is_none() || !given)
            throw ArgumentError(name + ": expected an array of points, got " +
                                std::string(py::str(py::type::of(object).attr("__name__"))));
        const char kind = given.dtype().kind();
        if (kind != 'f' && kind != 'i' && kind != 'u')
            throw ArgumentError(name + ": expected real numbers (a float array), got dtype " +
                                std::string(py::str(given.dtype())));
        const std::string expected =
            "(N, " + std::to_string(dimension) + ") or (" + std::to_string(dimension) + ",)";
        single_ = given.ndim() == 1;
        if (single_ && static_cast<std::size_t>(given.shape(0)) != dimension)  // as the C++ checks say it
            throw ArgumentError(name + " has " + std::to_string(given.shape(0)) +
                                " coordinates, the scene has " + std::to_string(dimension));
        if ((given.ndim() != 1 && given.ndim() != 2) ||
            static_cast<std::size_t>(given.shape(given.ndim() - 1)) != dimension)
            throw ArgumentError(name + ": expected shape " + expected + " for this " +
                                std::to_string(dimension) + "-dimensional scene, got " + shapeText(given));
        data_ = py::array_t<double, py::array::c_style>::ensure(given);
        count_ = single_ ? 1 : static_cast<std::size_t>(given.shape(0));
    }

    Eigen::Map<const Eigen::MatrixXd> PointArray::columns() const
    {
        return {data_.data(), static_cast<Eigen::Index>(dimension_), static_cast<Eigen::Index>(count_)};
    }

    std::pair<Eigen::MatrixXd, Eigen::MatrixXd> repeatToPair(const PointArray& a, const PointArray& b)
    {
        if (a.count() == b.count())
            return {a.columns(), b.columns()};
        if (a.count() == 1)
            return {a.columns().replicate(1, static_cast<Eigen::Index>(b.count())), b.columns()};
        if (b.count() == 1)
            return {a.columns(), b.columns().replicate(1, static_cast<Eigen::Index>(a.count()))};
        throw ArgumentError("starts and goals: " + std::to_string(a.count()) + " starts and " +
                            std::to_string(b.count()) +
                            " goals; give as many of each, or one of either to pair with all of the other");
    }

    py::array_t<double> toArray(const Eigen::VectorXd& values)
    {
        py::array_t<double> out(values.size());
        std::memcpy(out.mutable_data(), values.data(),
                    sizeof(double) * static_cast<std::size_t>(values.size()));
        return out;
    }

    py::array_t<double> toPointArray(const Eigen::MatrixXd& points, bool single)
    {
        py::array_t<double> out =
            single ? py::array_t<double>(points.rows()) : py::array_t<double>({points.cols(), points.rows()});
        std::memcpy(out.mutable_data(), points.data(),
                    sizeof(double) * static_cast<std::size_t>(points.size()));
        return out;
    }
}  // namespace ompl_hnt::python
