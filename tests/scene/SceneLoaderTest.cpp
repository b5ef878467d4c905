#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"

using namespace ompl_hnt;

TEST(SceneLoader, RejectsUnknownSpecs)
{
    EXPECT_THROW(loadScene("scene.txt"), ArgumentError);
    EXPECT_THROW(loadScene("gen:forest?trees=3"), ArgumentError);
}
