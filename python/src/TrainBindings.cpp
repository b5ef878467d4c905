#include <algorithm>

#include <pybind11/stl.h>

#include "Bindings.h"
#include "Interrupt.h"
#include "NumberChecks.h"
#include "Suggestions.h"
#include "TrainingOptions.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/train/Pipeline.h"

namespace ompl_hnt::python
{
    namespace
    {
        std::string keyword(std::string option)  // "--prior-epochs" -> "prior_epochs"
        {
            option.erase(0, 2);
            std::replace(option.begin(), option.end(), '-', '_');
            return option;
        }

        /** The pipeline's options from train()'s keywords, parsed by the ompl-hnt train command's own option
            definitions (so the same names, defaults, ranges and messages). */
        PipelineOptions pipelineOptions(const py::kwargs& keywords)
        {
            CLI::App app("train");
            cli::TrainingOptions o;
            cli::addTrainingOptions(app, o);
            cli::checkNumbers(app);
            std::vector<std::string> names, args;
            for (const CLI::Option* option : app.get_options())
                if (option->get_name().rfind("--", 0) == 0 && option->get_name() != "--help")
                    names.push_back(keyword(option->get_name()));
            for (const auto& [key, value] : keywords)
            {
                const std::string name = py::str(key);
                if (std::find(names.begin(), names.end(), name) == names.end())
                    throw ArgumentError("train: " + cli::unknownNameMessage("option", name, names));
                std::string flag = "--" + name;
                std::replace(flag.begin(), flag.end(), '_', '-');
                args.push_back(flag);
                args.push_back(py::isinstance<py::float_>(value) ? std::string(py::repr(value))
                                                                 : std::string(py::str(value)));
            }
            std::reverse(args.begin(), args.end());  // CLI11 parses a vector from its back
            try
            {
                app.parse(args);
            }
            catch (const CLI::ParseError& e)
            {
                std::string what = e.what();  // "--prior-epochs: ..." says prior_epochs=
                if (const std::size_t colon = what.find(':');
                    what.rfind("--", 0) == 0 && colon != std::string::npos)
                    what = keyword(what.substr(0, colon)) + what.substr(colon);
                throw ArgumentError("train: " + what);
            }
            return o.resolved();
        }

        PyModel train(const PyScene& scene, bool progress, const py::object& callback,
                      const std::optional<PyModel>& from, const py::kwargs& keywords)
        {
            PipelineOptions options = pipelineOptions(keywords);
            options.progress = progress;
            Interrupt interrupt;
            options.trainer.stop = [&interrupt] { return interrupt.requested(); };
            const std::size_t epochs = options.trainer.epochs;
            if (!callback.is_none())
                options.onEpoch = [&](const TrainingReport& r)
                {
                    py::gil_scoped_acquire acquire;
                    if (interrupt.pending())
                        return;
                    try
                    {
                        callback(py::dict(py::arg("epoch") = r.epochs, py::arg("epochs") = epochs,
                                          py::arg("steps") = r.steps, py::arg("loss") = r.finalLoss,
                                          py::arg("seconds") = r.seconds));
                    }
                    catch (py::error_already_set& e)
                    {
                        interrupt.raise(std::move(e));
                    }
                };
            TrainedField trained;
            {
                py::gil_scoped_release release;
                if (!from)
                    trained = trainTimeField(scene.scene, options);
                else
                {
                    TrainedField old;
                    old.model = from->loaded.field->model();
                    old.roadmap = from->loaded.roadmap;
                    trained = trainTimeField(scene.scene, options, old);
                }
            }
            interrupt.rethrow();  // nothing was written: a model is saved only by save()
            LoadedModel loaded;
            loaded.scene = scene.scene;
            loaded.speed =
                std::make_shared<const SpeedField>(scene.scene, trained.model.dMin, trained.model.dMax);
            loaded.field = std::make_shared<const TimeField>(trained.model);
            loaded.roadmap = trained.roadmap;
            return {loaded, trained.report};
        }
    }  // namespace

    void bindTraining(py::module_& m)
    {
        m.def("train", &train, py::arg("scene"), py::kw_only(), py::arg("progress") = true,
              py::arg("callback") = py::none(), py::arg("from_model") = std::optional<PyModel>{},
              R"(Trains a time field on scene: the sphere roadmap, the training pairs with their travel-time
bounds, then the network (what ompl-hnt train does, without writing a file; Model.save() writes one).

**options: the ompl-hnt train command's options by keyword, '-' written '_' (pairs=, nodes=, epochs=, batch=,
    lr=, mode=, width=, blocks=, seed=, threads=, prior_epochs=, grow_seconds=, ...), with its defaults,
    ranges and messages; see `ompl-hnt train --help`.
progress: progress on stderr (a bar on a terminal, plain lines otherwise).
callback: called after every epoch with a dict (epoch, epochs, steps, loss, seconds); an exception it raises
    stops the training and is raised from train().
from_model: a model of this scene before an edit (the same bounds): its roadmap is repaired where the edit
    touched it and its network fine-tuned (ompl-hnt train --from); a model of this very scene is returned as
    it is.

The GIL is released while training; Ctrl-C stops it at the next step and raises KeyboardInterrupt.
Raises ArgumentError (a ValueError) for an unknown option or a bad value.)");
    }
}  // namespace ompl_hnt::python
