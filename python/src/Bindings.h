#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/train/Trainer.h"

// The Python module's pieces: each file binds one concept; Module.cpp calls them in order.
namespace ompl_hnt::python
{
    namespace py = pybind11;

    /** A scene as Python holds it (immutable, shared with the models trained on it). */
    struct PyScene
    {
        std::shared_ptr<const Scene> scene;
    };

    /** A roadmap as Python holds it. */
    struct PyRoadmap
    {
        std::shared_ptr<const SphereRoadmap> roadmap;
    };

    /** A trained model: its scene, speed field, time field and roadmap, and how its training went (empty for
       a loaded model). */
    struct PyModel
    {
        LoadedModel loaded;
        TrainingReport report;
    };

    void bindErrors(py::module_& m);
    void bindScene(py::module_& m);
    void bindModel(py::module_& m);
    void bindTraining(py::module_& m);
    void bindPlanning(py::module_& m);
    void bindGroundTruth(py::module_& m);
}  // namespace ompl_hnt::python
