#include <gtest/gtest.h>

#include "ompl/TrainedBuilding.h"
#include "ompl_hnt/Error.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(ModelFiles, LoadModelLoadsFieldRoadmapAndSpeedAndChecksTheScene)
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
TEST(ModelFiles, ARoadmapThatWasNotSavedWithTheModelIsRefusedUnlessNamed)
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
    try
    {
        loadModel(t.scene, model);
        ADD_FAILURE() << "a roadmap that is not the model's loaded";
    }
    catch (const FileError& e)
    {
        EXPECT_EQ(e.path(), dir.path("m.hntr"));
        EXPECT_NE(std::string(e.what()).find("is not the roadmap saved with model"), std::string::npos);
    }
    auto fromFile = std::make_shared<HNTFields>(makeSpaceInformation(t.scene));
    fromFile->setModelPath(model);
    EXPECT_TRUE(mentions(setupErrorOf(fromFile), "is not the roadmap saved with model"));
    EXPECT_THROW(fromFile->rethrowSetupError(), FileError);
    // Named explicitly, another roadmap of the scene is the user's choice.
    stranger->save(dir.path("chosen.hntr"));
    ModelLoadOptions named;
    named.roadmapPath = dir.path("chosen.hntr");
    EXPECT_EQ(loadModel(t.scene, model, named).roadmap->fingerprint(), stranger->fingerprint());
    // Saving again pairs them again.
    savedModel(dir);
    EXPECT_EQ(loadModel(t.scene, model).roadmap->fingerprint(), t.roadmap->fingerprint());
}
