// HNTFields' setup: where its field and roadmap come from (model_path through loadModel, or the
// constructor) and the checks that they fit the space and the scene; setup() logs instead of throwing.
#include "ompl_hnt/Error.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/SceneValidityChecker.h"
#include "ompl_hnt/ompl/SpaceInformationScene.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    const Scene* HNTFields::scene() const
    {
        const auto* checker = dynamic_cast<const SceneValidityChecker*>(si_->getStateValidityChecker().get());
        return checker ? &checker->scene() : nullptr;
    }

    bool HNTFields::needsRoadmap() const
    {
        return options_.inference == Inference::Guided || options_.inference == Inference::Field;
    }

    std::shared_ptr<const Scene> HNTFields::checkerScene() const
    {
        if (const Scene* s = scene())
            return {si_->getStateValidityChecker(), s};  // shares the checker's ownership
        return nullptr;
    }

    std::shared_ptr<const Scene> HNTFields::sceneOfModel(const TimeFieldModel& model) const
    {
        if (auto s = checkerScene())
            return s;
        // The user's own checker: the roadmap's joins need the scene the model was trained in, which the
        // model names; it serves only if it is that scene (its fingerprint).
        const std::string advice =
            ": give the space a SceneValidityChecker (makeSpaceInformation), or pass "
            "the field and roadmap to the constructor";
        std::shared_ptr<const Scene> named;
        try
        {
            // A model trained on a SpaceInformation (trainTimeField(si)) is checked against this one.
            named = model.scene == kSpaceInformationSceneName ? makeScene(si_) : loadScene(model.scene);
        }
        catch (const Error& e)
        {
            throw ArgumentError(getName() +
                                ": the validity checker is not a SceneValidityChecker, and the scene "
                                "the model names cannot be loaded (" +
                                e.what() + ")" + advice);
        }
        const bool matches = model.sceneFingerprint != 0 && named->fingerprint() == model.sceneFingerprint;
        if (!matches && model.scene == kSpaceInformationSceneName)
            throw ArgumentError(getName() +
                                ": the model was trained on a SpaceInformation whose bounds or validity "
                                "checker differ from this one's (trainTimeField(si) on this one trains one "
                                "for it)");
        if (!matches)
            throw ArgumentError(getName() +
                                ": the validity checker is not a SceneValidityChecker, and the scene '" +
                                model.scene + "' the model names is not the one it was trained on" + advice);
        return named;
    }

    void HNTFields::loadModelFiles()
    {
        roadmap_.reset();
        field_ = TimeField::load(modelPath_);
        std::shared_ptr<const Scene> modelScene = checkerScene();
        if (!modelScene)
        {
            if (!needsRoadmap())
                return;  // nothing to check the model against but the bounds
            modelScene = sceneOfModel(field_->model());
        }
        ModelLoadOptions load;
        load.roadmapPath = roadmapPath_;
        load.loadRoadmap = needsRoadmap();
        load.allowOtherScene = allowOtherScene_;
        const LoadedModel model = loadModel(modelScene, field_, modelPath_, load);
        field_ = model.field;
        roadmap_ = needsRoadmap() ? model.roadmap : nullptr;  // only the roadmap it plans with
        if (!model.sceneMatches)
            OMPL_WARN(
                "%s: %s or its roadmap was built for scene '%s', not this one (allow_other_scene is set)",
                getName().c_str(), modelPath_.c_str(), field_->model().scene.c_str());
    }

    void HNTFields::checkGivenModel()
    {
        if (!field_)
            throw ArgumentError(getName() +
                                ": no time field (set model_path or pass one to the constructor)");
        const TimeFieldModel& m = field_->model();
        checkSpaceBounds(*si_->getStateSpace(), m.bounds, getName(), "model");
        if (const Scene* s = scene(); s && !m.fitsScene(*s))
        {
            if (!allowOtherScene_)
                checkModelFitsScene(m, *s, "the model given to " + getName());
            OMPL_WARN(
                "%s: the model given to it was trained on scene '%s', not this one (allow_other_scene "
                "is set)",
                getName().c_str(), m.scene.c_str());
        }
        if (roadmap_ || !needsRoadmap())
            return;
        if (roadmapPath_.empty())
            throw ArgumentError(getName() +
                                ": guided and field inference need a roadmap (set roadmap_path or pass one "
                                "to the constructor)");
        roadmap_ = SphereRoadmap::load(roadmapPath_,
                                       std::make_shared<const SpeedField>(sceneOfModel(m), m.dMin, m.dMax),
                                       allowOtherScene_);
    }

    void HNTFields::configure()
    {
        options_.check();
        realVectorBounds(*si_->getStateSpace(), getName());  // the space's type, before any file is read
        if (modelPath_.empty())
            checkGivenModel();
        else
        {
            loadModelFiles();
            checkSpaceBounds(*si_->getStateSpace(), field_->model().bounds, getName(), "model");
        }
        if (roadmap_ && roadmap_->dimension() != field_->dimension())
            throw ArgumentError(getName() + ": the roadmap is " + std::to_string(roadmap_->dimension()) +
                                "-D, the model " + std::to_string(field_->dimension()) + "-D");
    }

    void HNTFields::setup()
    {
        ob::Planner::setup();
        setupError_.clear();
        setupFailure_ = nullptr;
        try
        {
            configure();
        }
        catch (const std::exception& e)
        {
            const std::string what = e.what();
            setupError_ =
                what.rfind(getName() + ":", 0) == 0 ? what : getName() + ": " + what;  // name the planner
            setupFailure_ = std::current_exception();
            OMPL_ERROR("%s", setupError_.c_str());
            return;
        }
        if (!from_)
        {
            from_ = si_->allocState();
            to_ = si_->allocState();
        }
    }

    void HNTFields::rethrowSetupError() const
    {
        if (setupFailure_)
            std::rethrow_exception(setupFailure_);
    }
}  // namespace ompl_hnt
