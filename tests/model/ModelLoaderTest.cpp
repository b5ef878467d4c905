#include <gtest/gtest.h>

#include <functional>

#include "ompl/TrainedBuilding.h"
#include "ompl_hnt/Error.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(ModelLoader, LoadModelLoadsFieldRoadmapAndSpeedAndChecksTheScene)
{
    const Trained& t = Trained::get();
    TempDir dir;
    const std::string model = savedModel(dir);
    EXPECT_TRUE(std::filesystem::exists(dir.path("m.hntr")));
    const LoadedModel loaded = loadModel(t.scene, model);
    ASSERT_TRUE(loaded.field && loaded.roadmap && loaded.speed);
    EXPECT_EQ(loaded.roadmap->size(), t.roadmap->size());
    EXPECT_EQ(loaded.speed->dMax(), t.field->model().dMax);
    EXPECT_EQ(loaded.field->model().sceneFingerprint, t.scene->fingerprint());
    auto other = loadScene("gen:rooms2d?rows=2&cols=2&seed=4");
    EXPECT_THROW(loadModel(other, model), FileError);
    ModelLoadOptions allow;
    allow.allowOtherScene = true;
    allow.loadRoadmap = false;
    EXPECT_FALSE(loadModel(other, model, allow).sceneMatches);
    EXPECT_THROW(loadModel(loadScene("gen:rooms2d?rows=3&cols=3&seed=1"), model, allow), FileError);
}
TEST(ModelLoader, ARoadmapThatWasNotSavedWithTheModelIsRefusedUnlessNamed)
{
    // What a kill between the two renames of a save leaves: the model beside another roadmap of its scene.
    const Trained& t = Trained::get();
    TempDir dir;
    const std::string model = savedModel(dir);
    SphereRoadmapOptions reseeded;
    reseeded.seed = 2;
    const auto stranger = SphereRoadmap::build(t.speed, reseeded);
    ASSERT_NE(stranger->fingerprint(), t.roadmap->fingerprint());
    stranger->save(dir.path("m.hntr"));
    const std::string notItsOwn = dir.path("m.hntr") + ": is not the roadmap saved with model";
    EXPECT_TRUE(mentions(errorOf<FileError>([&] { loadModel(t.scene, model); }), notItsOwn));
    // Refused where the roadmap is not needed too: every use of the model sees the broken pair.
    ModelLoadOptions fieldOnly;
    fieldOnly.loadRoadmap = false;
    EXPECT_TRUE(mentions(errorOf<FileError>([&] { loadModel(t.scene, model, fieldOnly); }), notItsOwn));
    auto fromFile = std::make_shared<HNTFields>(makeSpaceInformation(t.scene));
    fromFile->setModelPath(model);
    EXPECT_TRUE(mentions(setupErrorOf(fromFile), "is not the roadmap saved with model"));
    EXPECT_THROW(fromFile->rethrowSetupError(), FileError);
    // Named explicitly, another roadmap of the scene is the user's choice.
    stranger->save(dir.path("chosen.hntr"));
    ModelLoadOptions named;
    named.roadmapPath = dir.path("chosen.hntr");
    EXPECT_EQ(loadModel(t.scene, model, named).roadmap->fingerprint(), stranger->fingerprint());
    // Without a roadmap beside it the field alone loads, and a use that needs the roadmap is refused.
    std::filesystem::remove(dir.path("m.hntr"));
    const LoadedModel alone = loadModel(t.scene, model, fieldOnly);
    EXPECT_TRUE(alone.field && !alone.roadmap);
    EXPECT_THROW(loadModel(t.scene, model), FileError);
    // Saving again pairs them again.
    savedModel(dir);
    EXPECT_EQ(loadModel(t.scene, model).roadmap->fingerprint(), t.roadmap->fingerprint());
}

TEST(ModelLoader, ARoadmapBuiltForAnotherSceneOfTheSameBoundsIsRefusedUnlessAllowed)
{
    const Trained& t = Trained::get();
    TempDir dir;
    const std::string model = savedModel(dir);
    const auto other = loadScene("gen:rooms2d?rows=2&cols=2&seed=4");
    ASSERT_LT(other->bounds().firstDifferingAxis(t.scene->bounds()), 0);
    ASSERT_NE(other->fingerprint(), t.scene->fingerprint());
    const auto otherSpeed = std::make_shared<const SpeedField>(other, t.speed->dMin(), t.speed->dMax());
    SphereRoadmap::build(otherSpeed)->save(dir.path("other.hntr"));
    ModelLoadOptions named;
    named.roadmapPath = dir.path("other.hntr");
    EXPECT_TRUE(mentions(errorOf<FileError>([&] { loadModel(t.scene, model, named); }),
                         dir.path("other.hntr") + ": roadmap file: built for scene"));
    named.allowOtherScene = true;
    const LoadedModel allowed = loadModel(t.scene, model, named);
    EXPECT_FALSE(allowed.sceneMatches);
    EXPECT_FALSE(allowed.roadmap->fitsScene(*t.scene));
    EXPECT_TRUE(loadModel(t.scene, model).sceneMatches);
}
