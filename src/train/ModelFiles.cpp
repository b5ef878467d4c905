#include "ompl_hnt/train/ModelFiles.h"

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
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
