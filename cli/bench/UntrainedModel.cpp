#include "UntrainedModel.h"

#include <random>

#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/train/Trainer.h"

namespace ompl_hnt::cli
{
    UntrainedModel::UntrainedModel(const std::shared_ptr<const Scene>& scene, const std::string& modelPath)
    {
        ModelLoadOptions load;
        const LoadedModel trained = loadModel(scene, modelPath, load);
        PairOptions pairs;
        pairs.pairs = 20000;
        TrainerOptions training;
        training.epochs = kSteps * training.batch / pairs.pairs;
        auto data = std::make_shared<PairDataset>(PairGenerator(trained.roadmap).generate(pairs));
        nn::TimeNetwork<float> net(trained.field->model().architecture);
        Trainer(data, Normalisation::of(scene->bounds()), training).train(net);
        TrainedField untrained;
        untrained.model =
            TimeFieldModel::fromNetwork(net, scene->bounds(), trained.speed->dMin(), trained.speed->dMax());
        untrained.model.scene = scene->name();
        untrained.model.mode = "untrained";
        untrained.model.sceneFingerprint = scene->fingerprint();
        untrained.roadmap = trained.roadmap;
        folder_ = std::filesystem::temp_directory_path() /
                  ("ompl-hnt-untrained-" + std::to_string(std::random_device()()));
        std::filesystem::create_directories(folder_);
        saveModel(untrained, path());
    }

    UntrainedModel::~UntrainedModel()
    {
        std::error_code ignored;
        std::filesystem::remove_all(folder_, ignored);
    }
}  // namespace ompl_hnt::cli
