#pragma once

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/scene/SceneLoader.h"

// The roadmap of a 3x3-room building and small pair options, shared by the pair tests.
namespace ompl_hnt::test
{
    inline std::shared_ptr<const SphereRoadmap> rooms()
    {
        static const auto rm =
            SphereRoadmap::build(std::make_shared<SpeedField>(loadScene("gen:rooms2d?rows=3&cols=3&seed=1")));
        return rm;
    }

    inline PairOptions few(std::size_t n)
    {
        PairOptions o;
        o.pairs = n;
        o.sources = 64;
        return o;
    }
}  // namespace ompl_hnt::test
