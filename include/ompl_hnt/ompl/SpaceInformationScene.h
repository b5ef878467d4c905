#pragma once

#include <ompl/base/SpaceInformation.h>

#include <memory>
#include <string>

#include "ompl_hnt/scene/Scene.h"
#include "ompl_hnt/train/Pipeline.h"

namespace ompl_hnt
{
    /** \brief The name of a scene made from a SpaceInformation, as a model trained on one records it:
        HNTFields given such a model (model_path) checks it against its own SpaceInformation. */
    inline const std::string kSpaceInformationSceneName = "ompl:SpaceInformation";

    /** \brief A scene for a user's own OMPL problem, with no scene file: the bounds of \e si's space (real
        coordinates: a RealVectorStateSpace or a compound of them), validity from its checker, clearance from
        the checker where it computes one (StateValidityChecker::clearance(), its specs' clearance computation
        type not NONE, as MoveIt's) and else estimated by sampling along fixed directions at the space's
        validity-checking resolution; motions checked at that resolution, as OMPL's DiscreteMotionValidator
        does. Its fingerprint covers the bounds and the checker's verdict on 1,024 fixed states. The checker
        sees only states inside the bounds, one call at a time. \e si must be set up and outlive the scene.
        Throws ArgumentError for another kind of space or no checker. */
    std::shared_ptr<const Scene> makeScene(const ompl::base::SpaceInformationPtr& si);

    /** \brief trainTimeField() on makeScene(\e si): a model and roadmap for the user's own OMPL problem,
        for HNTFields on that SpaceInformation (pass them to its constructor, or save the model and set
        model_path). */
    TrainedField trainTimeField(const ompl::base::SpaceInformationPtr& si, PipelineOptions options);
}  // namespace ompl_hnt
