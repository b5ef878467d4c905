#include "ompl_hnt/model/ModelLoader.h"

#include <filesystem>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    namespace
    {
        /** The roadmap loadModel() uses, or null where none is needed and none lies beside the model. */
        std::shared_ptr<const SphereRoadmap> loadRoadmapOf(const LoadedModel& model,
                                                           const std::string& modelPath,
                                                           const ModelLoadOptions& options)
        {
            if (!options.roadmapPath.empty())  // the user's choice of roadmap
                return SphereRoadmap::load(options.roadmapPath, model.speed, options.allowOtherScene);
            const std::string beside = TimeFieldModel::roadmapPathFor(modelPath);
            std::error_code ec;
            if (!options.loadRoadmap && !std::filesystem::exists(beside, ec))
                return nullptr;
            auto roadmap = SphereRoadmap::load(beside, model.speed, options.allowOtherScene);
            checkRoadmapBelongsToModel(model.field->model(), modelPath, *roadmap, beside);
            return roadmap;
        }
    }  // namespace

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

    void checkRoadmapBelongsToModel(const TimeFieldModel& model, const std::string& modelPath,
                                    const SphereRoadmap& roadmap, const std::string& roadmapPath)
    {
        if (model.roadmapFingerprint != 0 && model.roadmapFingerprint != roadmap.fingerprint())
            throw FileError(roadmapPath, "is not the roadmap saved with model '" + modelPath +
                                             "' (a save was interrupted, or the file was replaced): train "
                                             "again, or name a roadmap explicitly (--roadmap, roadmap_path)");
    }

    LoadedModel loadModel(std::shared_ptr<const Scene> scene, const std::string& modelPath,
                          const ModelLoadOptions& options)
    {
        if (!scene)
            throw ArgumentError("loadModel: no scene");
        return loadModel(std::move(scene), TimeField::load(modelPath), modelPath, options);
    }

    LoadedModel loadModel(std::shared_ptr<const Scene> scene, std::shared_ptr<const TimeField> field,
                          const std::string& modelPath, const ModelLoadOptions& options)
    {
        if (!scene || !field)
            throw ArgumentError("loadModel: no scene or no field");
        LoadedModel out;
        out.field = std::move(field);
        const TimeFieldModel& m = out.field->model();
        checkModelFitsScene(m, *scene, modelPath, options.allowOtherScene);
        out.scene = std::move(scene);
        out.speed = std::make_shared<const SpeedField>(out.scene, m.dMin, m.dMax);
        out.roadmap = loadRoadmapOf(out, modelPath, options);
        out.sceneMatches = m.fitsScene(*out.scene) && (!out.roadmap || out.roadmap->fitsScene(*out.scene));
        return out;
    }
}  // namespace ompl_hnt
