#pragma once

#include <memory>
#include <string>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    /** \brief A trained model as planners use it: the scene, the speed field S* with the parameters the
        model was trained with, the time field, and the roadmap that guides HNTFields. */
    struct LoadedModel
    {
        std::shared_ptr<const Scene> scene;
        std::shared_ptr<const SpeedField> speed;
        std::shared_ptr<const TimeField> field;
        std::shared_ptr<const SphereRoadmap> roadmap;  ///< null when not needed and not beside the model
        /// false only when ModelLoadOptions::allowOtherScene let a model or roadmap of another scene through
        bool sceneMatches = true;
    };

    /** \brief What loadModel() loads and checks. */
    struct ModelLoadOptions
    {
        /// The roadmap to use instead of the one saved beside the model (TimeFieldModel::roadmapPathFor);
        /// empty: the one beside it, which must be the one saved with the model.
        std::string roadmapPath;
        /// Whether the caller needs the roadmap (guided and field inference). When false, a missing roadmap
        /// is no error, but one beside the model is still checked to be the model's: a model beside
        /// another model's roadmap (an interrupted save, a file copied over) is refused by every use.
        bool loadRoadmap = true;
        /// Accept a model or roadmap built for another scene (their fingerprints differ): they then describe
        /// a world that is not this one, so plans may fail re-validation.
        bool allowOtherScene = false;
    };

    /** \brief Loads model file \e modelPath and its roadmap for \e scene: the one loader of the planner,
        the CLI and the benchmarks. Throws FileError naming the file when it is unreadable or malformed, when
        its bounds or dimension differ from the scene's (always: the network's coordinates are the
        bounds'), when it or its roadmap was built for another scene (unless \e options.allowOtherScene),
        or when the roadmap beside the model is not the one saved with it. */
    LoadedModel loadModel(std::shared_ptr<const Scene> scene, const std::string& modelPath,
                          const ModelLoadOptions& options = {});

    /** \brief loadModel() for a field already read from \e modelPath: the same checks and roadmap, the file
        not read again. */
    LoadedModel loadModel(std::shared_ptr<const Scene> scene, std::shared_ptr<const TimeField> field,
                          const std::string& modelPath, const ModelLoadOptions& options = {});

    /** \brief Throws FileError naming \e modelPath unless \e model fits \e scene: same dimension and bounds,
        and, unless \e allowOtherScene, the scene's fingerprint when the file records one. */
    void checkModelFitsScene(const TimeFieldModel& model, const Scene& scene, const std::string& modelPath,
                             bool allowOtherScene = false);

    /** \brief Throws FileError naming \e roadmapPath when the model records the fingerprint of the roadmap
        saved beside it and \e roadmap is another (a save interrupted between the two files, or a file
        replaced by hand). */
    void checkRoadmapBelongsToModel(const TimeFieldModel& model, const std::string& modelPath,
                                    const SphereRoadmap& roadmap, const std::string& roadmapPath);
}  // namespace ompl_hnt
