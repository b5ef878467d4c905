#pragma once

#include <memory>
#include <string>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/train/Pipeline.h"

namespace ompl_hnt
{
    /** \brief A trained model as planners use it: the scene, the speed field S* with the parameters the
        model was trained with, the time field, and the roadmap that guides HNTFields. */
    struct LoadedModel
    {
        std::shared_ptr<const Scene> scene;
        std::shared_ptr<const SpeedField> speed;
        std::shared_ptr<const TimeField> field;
        std::shared_ptr<const SphereRoadmap> roadmap;  ///< null when loaded without it
        bool sceneMatches =
            true;  ///< false only when ModelLoadOptions::allowOtherScene let a mismatch through
    };

    /** \brief What loadModel() loads and checks. */
    struct ModelLoadOptions
    {
        std::string roadmapPath;  ///< empty: beside the model (TimeFieldModel::roadmapPathFor)
        bool loadRoadmap = true;  ///< false for the pure-field uses (mpc, gradient, heuristics, pictures)
        /// Accept a model trained on another scene (its fingerprint differs): the field then describes a
        /// world that is not this one, so plans may fail re-validation.
        bool allowOtherScene = false;
    };

    /** \brief Loads model file \e modelPath (and its roadmap) for \e scene in one call. Throws FileError
        naming the file when it is unreadable or malformed, when its bounds or dimension differ from the
        scene's (always: the network's coordinates are the bounds'), or when it was trained on another scene
        (unless \e options.allowOtherScene). */
    LoadedModel loadModel(std::shared_ptr<const Scene> scene, const std::string& modelPath,
                          const ModelLoadOptions& options = {});

    /** \brief Throws FileError naming \e modelPath unless \e model fits \e scene: same dimension and bounds,
        and, unless \e allowOtherScene, the scene's fingerprint when the file records one. */
    void checkModelFitsScene(const TimeFieldModel& model, const Scene& scene, const std::string& modelPath,
                             bool allowOtherScene = false);

    /** \brief Throws FileError naming \e roadmapPath when the model records the fingerprint of the roadmap
        saved beside it and \e roadmap is another (a save interrupted between the two files, or a file
       replaced by hand). */
    void checkRoadmapBelongsToModel(const TimeFieldModel& model, const std::string& modelPath,
                                    const SphereRoadmap& roadmap, const std::string& roadmapPath);

    /** \brief Writes the trained model to \e modelPath and its roadmap beside it, each atomically: the
        roadmap first, then the model, which records the roadmap's fingerprint. A kill between the two leaves
        the old model beside a roadmap that is not its own, which loading then refuses. */
    void saveModel(const TrainedField& trained, const std::string& modelPath);
}  // namespace ompl_hnt
