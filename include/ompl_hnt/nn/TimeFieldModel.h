#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "ompl_hnt/geometry/Bounds.h"
#include "ompl_hnt/nn/TimeNetwork.h"
#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief Everything a trained time field is: the network (architecture, Fourier matrix, weights), the
        scene's bounds (which fix the normalisation x = (q - centre) / longest side), the speed parameters
        it was trained with, and how it was trained; for a residual field, also the frozen prior network it
        corrects. Saved as a versioned binary ".hnt" file with a checksum, written atomically; load() checks
        all of it and says exactly what is wrong (formats 1, without a prior section, 2, without the scene's
        fingerprint, and 3, without the roadmap's, still load). A model travels with its roadmap, x.hnt beside
        x.hntr, and records that roadmap's fingerprint, so a roadmap that does not belong beside it is
       refused. */
    struct TimeFieldModel
    {
        nn::Architecture architecture;
        nn::Vector<float> parameters;
        nn::Matrix<float> fourier;
        std::shared_ptr<const nn::TimeNetwork<float>> prior;  ///< null unless a residual field
        Bounds bounds;
        double dMin = 0, dMax = 0;
        std::string scene, mode;
        std::uint64_t pairs = 0, epochs = 0;
        double trainSeconds = 0;
        std::uint64_t sceneFingerprint = 0;  ///< Scene::fingerprint() of the training scene; 0: not recorded
        /// SphereRoadmap::fingerprint() of the roadmap saved beside it (saveModel()); 0: not recorded
        std::uint64_t roadmapFingerprint = 0;

        /** \brief Takes the network's current weights. */
        static TimeFieldModel fromNetwork(const nn::TimeNetwork<float>& net, const Bounds& bounds,
                                          double dMin, double dMax);

        nn::TimeNetwork<float> network() const;

        Eigen::VectorXd centre() const { return bounds.center(); }
        double scale() const { return bounds.maxExtent(); }

        /** \brief True when the model was trained on \e scene (same fingerprint) or does not say (0). */
        bool fitsScene(const Scene& scene) const;

        void save(const std::string& path) const;
        static TimeFieldModel load(const std::string& path);

        /** \brief Where the roadmap of model file \e modelPath lives: x.hnt -> x.hntr, else path + ".hntr".
         */
        static std::string roadmapPathFor(const std::string& modelPath);
    };
}  // namespace ompl_hnt
