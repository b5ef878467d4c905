#include "ompl_hnt/train/ModelFiles.h"

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    void checkModelFitsScene(const TimeFieldModel& model, const Scene& scene, const std::string& modelPath,
                             bool allowOtherScene)
    {
        if (model.bounds.dimension() != scene.dimension())
            throw FileError(modelPath, "a " + std::to_string(model.bounds.dimension()) +
                                           "-D model, the scene '" + scene.name() + "' is " +
                                           std::to_string(scene.dimension()) + "-D");
        if (scene.bounds().firstDifferingAxis(model.bounds) >= 0)
            throw FileError(modelPath, "trained on scene '" + model.scene +
                                           "' whose bounds differ from those of '" + scene.name() + "'");
        if (!allowOtherScene && !model.fitsScene(scene))
            throw FileError(modelPath, "trained on scene '" + model.scene + "', which is not '" +
                                           scene.name() +
                                           "' (their obstacles, bounds or robot differ): train a model for "
                                           "this scene, or allow another scene's model explicitly");
    }

    LoadedModel loadModel(std::shared_ptr<const Scene> scene, const std::string& modelPath,
                          const ModelLoadOptions& options)
    {
        if (!scene)
            throw ArgumentError("loadModel: no scene");
        LoadedModel out;
        out.field = TimeField::load(modelPath);
        const TimeFieldModel& m = out.field->model();
        out.sceneMatches = m.fitsScene(*scene);
        checkModelFitsScene(m, *scene, modelPath, options.allowOtherScene);
        out.scene = std::move(scene);
        out.speed = std::make_shared<const SpeedField>(out.scene, m.dMin, m.dMax);
        if (!options.loadRoadmap)
            return out;
        if (!options.roadmapPath.empty())  // the user's choice of roadmap
            out.roadmap = SphereRoadmap::load(options.roadmapPath, out.speed);
        else
        {
            const std::string beside = TimeFieldModel::roadmapPathFor(modelPath);
            out.roadmap = SphereRoadmap::load(beside, out.speed);
            checkRoadmapBelongsToModel(m, modelPath, *out.roadmap, beside);
        }
        return out;
    }

    void checkRoadmapBelongsToModel(const TimeFieldModel& model, const std::string& modelPath,
                                    const SphereRoadmap& roadmap, const std::string& roadmapPath)
    {
        if (model.roadmapFingerprint != 0 && model.roadmapFingerprint != roadmap.fingerprint())
            throw FileError(roadmapPath, "is not the roadmap saved with model '" + modelPath +
                                             "' (a save was interrupted, or the file was replaced): train "
                                             "again, or name a roadmap explicitly");
    }

    void saveModel(const TrainedField& trained, const std::string& modelPath)
    {
        if (!trained.roadmap)
            throw ArgumentError("saveModel: the trained field has no roadmap");
        trained.roadmap->save(TimeFieldModel::roadmapPathFor(modelPath));
        TimeFieldModel model = trained.model;
        model.roadmapFingerprint = trained.roadmap->fingerprint();
        model.save(modelPath);
    }
}  // namespace ompl_hnt
