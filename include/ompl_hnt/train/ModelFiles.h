#pragma once

#include <string>

#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/train/Pipeline.h"

namespace ompl_hnt
{
    /** \brief Writes the trained model to \e modelPath and its roadmap beside it, each atomically: the
        roadmap first, then the model, which records the roadmap's fingerprint. A kill between the two leaves
        the old model beside a roadmap that is not its own, which loadModel() then refuses. */
    void saveModel(const TrainedField& trained, const std::string& modelPath);
}  // namespace ompl_hnt
