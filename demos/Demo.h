// What the demos share: the query they plan (opposite corners of a building, across its rooms) and, for those
// that need one, a time field. Training the real thing takes minutes (`ompl-hnt train`); the demos train a
// small network for a few seconds instead, or load a model given on the command line.
#pragma once

#include <ompl/geometric/SimpleSetup.h>

#include <string>

#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/train/Pipeline.h"
#include "ompl_hnt/train/Trainer.h"

namespace demo
{
    /** \brief Start 2 units in from the scene's low corner, goal 2 units in from the high one. */
    inline void setCornerQuery(ompl::geometric::SimpleSetup& ss, const ompl_hnt::Scene& scene)
    {
        ompl::base::ScopedState<> start(ss.getSpaceInformation()), goal(ss.getSpaceInformation());
        for (unsigned i = 0; i < 2; ++i)
        {
            start[i] = scene.bounds().lo()[i] + 2.0;
            goal[i] = scene.bounds().hi()[i] - 2.0;
        }
        ss.setStartAndGoalStates(start, goal);
    }

    /** \brief argv[i], or \e fallback when it is missing or "-". */
    inline std::string argument(int argc, char** argv, int i, const std::string& fallback)
    {
        return argc > i && std::string(argv[i]) != "-" ? argv[i] : fallback;
    }

    /** \brief HNTFields with a small field trained on \e scene (a roadmap of \e nodes nodes, not grown, 32
       Fourier frequencies, two blocks, ten epochs): seconds for a small scene, minutes for a mobile
       manipulator, where `ompl-hnt train` spends many. */
    inline std::shared_ptr<ompl_hnt::HNTFields> smallTrainedPlanner(
        const ompl::base::SpaceInformationPtr& si, const std::shared_ptr<const ompl_hnt::Scene>& scene,
        std::size_t nodes, std::size_t pairs)
    {
        using namespace ompl_hnt;
        PipelineOptions o;
        o.roadmap.maxNodes = nodes;
        o.roadmap.growSeconds = 0;  // a demo's small field: its node budget as given, not grown
        o.pairs.pairs = pairs;
        o.architecture.frequencies = 32;
        o.architecture.blocks = 2;
        o.trainer.epochs = 10;
        o.trainer.learningRate = 3e-3;
        const TrainedField trained = trainTimeField(scene, o);
        return std::make_shared<HNTFields>(si, std::make_shared<const TimeField>(trained.model),
                                           trained.roadmap);
    }

    struct Model
    {
        std::shared_ptr<const ompl_hnt::Scene> scene;
        std::shared_ptr<const ompl_hnt::SphereRoadmap> roadmap;
        std::shared_ptr<const ompl_hnt::TimeField> field;
    };

    /** argv[1]: a scene (default: 3x3 rooms); argv[2]: a model from `ompl-hnt train` on it (its roadmap
        beside it), else a small one trained here. */
    inline Model loadOrTrain(int argc, char** argv)
    {
        using namespace ompl_hnt;
        Model m;
        m.scene = loadScene(argc > 1 ? argv[1] : "gen:rooms2d?rows=3&cols=3&seed=1");
        if (argc > 2)
        {
            const LoadedModel loaded = loadModel(m.scene, argv[2]);
            m.field = loaded.field;
            m.roadmap = loaded.roadmap;
            return m;
        }
        auto speed = std::make_shared<const SpeedField>(m.scene);
        m.roadmap = SphereRoadmap::build(speed);
        PairOptions pairs;
        pairs.pairs = 10000;
        auto data = std::make_shared<PairDataset>(PairGenerator(m.roadmap).generate(pairs));
        nn::Architecture architecture;
        architecture.dimension = static_cast<std::uint32_t>(m.scene->dimension());
        architecture.frequencies = 32;
        architecture.blocks = 2;
        architecture.headWidth = 32;
        nn::TimeNetwork<float> net(architecture);
        TrainerOptions training;
        training.epochs = 10;
        training.learningRate = 3e-3;
        Trainer(data, Normalisation::of(m.scene->bounds()), training).train(net);
        m.field = std::make_shared<const TimeField>(
            TimeFieldModel::fromNetwork(net, m.scene->bounds(), speed->dMin(), speed->dMax()));
        return m;
    }
}  // namespace demo
