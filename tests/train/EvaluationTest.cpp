#include <gtest/gtest.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/train/Evaluation.h"
#include "train/SmallTraining.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(Evaluation, TheGroundTruthAgreesWithItselfAndBadShapesAreRefused)
{
    Small s;
    const FastMarching fm(*s.field, defaultFmmResolution(*s.scene));
    const TimePredictor fmm = fastMarchingPredictor(fm);
    const FieldEvaluation e = evaluatePredictor(fmm, *s.field, 60, 6);
    EXPECT_EQ(e.all.pairs, 60u);
    EXPECT_EQ(e.all.medianRelativeError, 0.0);
    EXPECT_EQ(e.all.directionAgreement, 1.0);
    EXPECT_LT(e.all.straightLineAgreement, 1.0);
    const TimePredictor truncated = [&](const Eigen::MatrixXd& starts, const Eigen::VectorXd& goal,
                                        Eigen::VectorXd& T, Eigen::MatrixXd& grad)
    {
        fmm(starts, goal, T, grad);
        T.conservativeResize(T.size() - 1);
    };
    EXPECT_THROW(evaluatePredictor(truncated, *s.field, 60, 6), ArgumentError);
}
