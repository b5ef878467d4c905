#include "Bindings.h"
#include "ompl_hnt/Error.h"

namespace ompl_hnt::python
{
    namespace
    {
        // The module's exception types, alive as long as the interpreter (never released: the translator may
        // run until the end).
        PyObject* error = nullptr;
        PyObject* fileError = nullptr;
        PyObject* argumentError = nullptr;

        void raiseFileError(const FileError& e)
        {
            py::object instance =
                py::reinterpret_steal<py::object>(PyObject_CallFunction(fileError, "s", e.what()));
            if (!instance)
                return;  // the call's own error stands
            instance.attr("path") = e.path();
            instance.attr("line") = e.line();
            PyErr_SetObject(fileError, instance.ptr());
        }
    }  // namespace

    void bindErrors(py::module_& m)
    {
        error = PyErr_NewExceptionWithDoc(
            "ompl_hnt.Error", "Base class of the errors ompl_hnt raises on bad input; the message says what.",
            PyExc_Exception, nullptr);
        py::tuple fileBases = py::make_tuple(py::handle(error), py::handle(PyExc_OSError));
        fileError = PyErr_NewExceptionWithDoc(
            "ompl_hnt.FileError",
            "A file that cannot be read or is malformed (scene, map, mesh, URDF, model, roadmap): an OSError "
            "whose message reads 'path[:line]: what is wrong'; .path is the file, .line its 1-based line (0: "
            "none).",
            fileBases.ptr(), nullptr);
        py::tuple valueBases = py::make_tuple(py::handle(error), py::handle(PyExc_ValueError));
        argumentError = PyErr_NewExceptionWithDoc(
            "ompl_hnt.ArgumentError",
            "A value out of range, of the wrong dimension, not finite or otherwise unusable: a ValueError.",
            valueBases.ptr(), nullptr);
        m.attr("Error") = py::handle(error);
        m.attr("FileError") = py::handle(fileError);
        m.attr("ArgumentError") = py::handle(argumentError);
        py::register_exception_translator(
            [](std::exception_ptr p)
            {
                try
                {
                    if (p)
                        std::rethrow_exception(p);
                }
                catch (const FileError& e)
                {
                    raiseFileError(e);
                }
                catch (const ArgumentError& e)
                {
                    PyErr_SetString(argumentError, e.what());
                }
                catch (const Error& e)
                {
                    PyErr_SetString(error, e.what());
                }
            });
    }
}  // namespace ompl_hnt::python
