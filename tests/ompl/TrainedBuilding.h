#pragma once

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <filesystem>

#include "TestUtil.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/train/Trainer.h"

// The trained building the planner tests share, and their helpers.
namespace ompl_hnt::test
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    /** A 2x2-room building with its roadmap and a briefly trained field, shared by the tests (a few
        seconds to build, 20 s under AddressSanitizer). The planner must work with an imperfect field: guided
        inference leans on the roadmap. ctest runs each test in its own process, so the first one saves the
        model and roadmap in the build tree (OMPL_HNT_TEST_CACHE, named for this test program's build) and
        the others load them; a file that does not load (another process halfway through writing it) is
        trained again. */
    struct Trained
    {
        std::shared_ptr<const Scene> scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=3");
        std::shared_ptr<const SpeedField> speed;
        std::shared_ptr<const SphereRoadmap> roadmap;
        std::shared_ptr<const TimeField> field;

        Trained()
        {
            const std::string cached = cachePath();
            try
            {
                const LoadedModel loaded = loadModel(scene, cached);
                speed = loaded.speed;
                roadmap = loaded.roadmap;
                field = loaded.field;
                return;
            }
            catch (const std::exception&)
            {
            }
            train();
            TrainedField trained;
            trained.model = field->model();
            trained.roadmap = roadmap;
            const std::filesystem::path dir = std::filesystem::path(cached).parent_path();
            std::filesystem::create_directories(dir);
            for (const auto& old : std::filesystem::directory_iterator(dir))  // earlier builds' files
                std::filesystem::remove(old.path());
            saveModel(trained, cached);
        }

        void train()
        {
            speed = std::make_shared<SpeedField>(scene);
            roadmap = SphereRoadmap::build(speed);
            PairOptions po;
            po.pairs = 4000;
            po.sources = 64;
            auto data = std::make_shared<PairDataset>(PairGenerator(roadmap).generate(po));
            nn::Architecture a;
            a.frequencies = 16;
            a.blocks = 1;
            a.headWidth = 16;
            nn::TimeNetwork<float> net(a);
            TrainerOptions to;
            to.epochs = 10;
            to.batch = 500;
            to.learningRate = 3e-3;
            Trainer(data, Normalisation::of(scene->bounds()), to).train(net);
            TimeFieldModel model =
                TimeFieldModel::fromNetwork(net, scene->bounds(), speed->dMin(), speed->dMax());
            model.scene = scene->name();
            model.sceneFingerprint = scene->fingerprint();
            field = std::make_shared<TimeField>(std::move(model));
        }

        /** The cache file of this build of the test program: a rebuilt library relinks it, a new name. */
        static std::string cachePath()
        {
            const auto built = std::filesystem::last_write_time("/proc/self/exe").time_since_epoch().count();
            return std::string(OMPL_HNT_TEST_CACHE) + "/trained-building-" +
                   std::to_string(static_cast<unsigned long long>(built)) + ".hnt";
        }

        static const Trained& get()
        {
            static const Trained trained;
            return trained;
        }
    };

    inline ob::ScopedState<> state(const ob::SpaceInformationPtr& si, double x, double y)
    {
        ob::ScopedState<> s(si);
        s[0] = x;
        s[1] = y;
        return s;
    }

    /** Far corners of the building: the query crosses rooms. */
    inline void setFarQuery(og::SimpleSetup& ss, const Scene& scene)
    {
        const auto hi = scene.bounds().hi();
        ss.setStartAndGoalStates(state(ss.getSpaceInformation(), 1.5, 1.5),
                                 state(ss.getSpaceInformation(), hi[0] - 1.5, hi[1] - 1.5));
    }

    /** The fixture's model and roadmap saved as \e dir/m.hnt (and m.hntr beside it); the model's path. */
    inline std::string savedModel(const TempDir& dir)
    {
        const Trained& t = Trained::get();
        TrainedField trained;
        trained.model = t.field->model();
        trained.roadmap = t.roadmap;
        const std::string model = dir.path("m.hnt");
        saveModel(trained, model);
        return model;
    }

    /** The far query benchmarked with \e planners, \e runs runs each of at most \e seconds. */
    inline ompl::tools::Benchmark::CompleteExperiment benchmarkFarQuery(
        const ob::SpaceInformationPtr& si, const std::vector<ob::PlannerPtr>& planners, unsigned runs,
        double seconds)
    {
        og::SimpleSetup ss(si);
        setFarQuery(ss, *Trained::get().scene);
        ompl::tools::Benchmark benchmark(ss, "far query");
        for (const auto& p : planners)
            benchmark.addPlanner(p);
        benchmark.benchmark(
            ompl::tools::Benchmark::Request(seconds, 4096.0, runs, 0.05, false, false, false));
        return benchmark.getRecordedExperimentData();
    }

    inline std::shared_ptr<HNTFields> planner(const ob::SpaceInformationPtr& si,
                                              const std::string& inference = "guided")
    {
        const Trained& t = Trained::get();
        auto p = std::make_shared<HNTFields>(si, t.field, t.roadmap);
        p->setInference(inference);
        return p;
    }
    /** What setup() said was wrong (it logs and keeps the reason instead of throwing). */
    inline std::string setupErrorOf(const std::shared_ptr<HNTFields>& p)
    {
        p->setup();
        return p->setupError();
    }

    inline bool mentions(const std::string& text, const std::string& what)
    {
        return text.find(what) != std::string::npos;
    }
}  // namespace ompl_hnt::test
