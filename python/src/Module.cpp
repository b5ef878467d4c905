#include <ompl/util/Console.h>

#include "Bindings.h"
#include "ompl_hnt/Error.h"

namespace
{
    /** OMPL's console messages (its planners and ours log through it) from \e level's name. */
    void setLogLevel(const std::string& level)
    {
        namespace msg = ompl::msg;
        const std::vector<std::pair<std::string, msg::LogLevel>> levels{{"debug", msg::LOG_DEBUG},
                                                                        {"info", msg::LOG_INFO},
                                                                        {"warn", msg::LOG_WARN},
                                                                        {"error", msg::LOG_ERROR},
                                                                        {"none", msg::LOG_NONE}};
        for (const auto& [name, value] : levels)
            if (name == level)
                return msg::setLogLevel(value);
        throw ompl_hnt::ArgumentError("set_log_level: '" + level +
                                      "': expected 'debug', 'info', 'warn', 'error' or 'none'");
    }
}  // namespace

PYBIND11_MODULE(ompl_hnt, m)
{
    using namespace ompl_hnt::python;
    m.doc() =
        R"(H-NTFields for Python: hierarchical neural time fields for motion planning, numpy in, numpy out.

    import ompl_hnt
    scene = ompl_hnt.load_scene("gen:rooms2d?rows=2&cols=2&seed=1")
    model = ompl_hnt.train(scene, epochs=20)          # ompl-hnt train's options by keyword
    T = model.time(starts, goals)                     # (N, d) arrays in, (N,) out, one batched call
    path = ompl_hnt.plan(model, start, goal)          # HNTFields in OMPL; path.states is (n, d)

Scenes: load_scene, Scene (bounds, is_valid, clearance, sample_free). Training: train, Model (save, load,
time, time_and_gradient, speed, roadmap), load_model. Planning: plan, plan_batch, Path. Ground truth: fmm.
Console: set_log_level (OMPL's messages). Errors: Error, FileError (an OSError), ArgumentError (a ValueError).)";
    bindErrors(m);
    bindScene(m);
    bindModel(m);
    bindTraining(m);
    bindPlanning(m);
    bindGroundTruth(m);
    m.def("set_log_level", &setLogLevel, py::arg("level"),
          "OMPL's console messages, which its planners and HNTFields write: 'debug', 'info' (OMPL's "
          "default), 'warn', 'error' or 'none'.");
}
