#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/train/Evaluation.h"
#include "train/SmallTraining.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(TimeFieldModel, SaveLoadGivesBitIdenticalOutputsAndBadFilesAreNamed)
{
    Small s;
    TempDir dir;
    nn::TimeNetwork<float> net(Small::architecture());
    TimeFieldModel model =
        TimeFieldModel::fromNetwork(net, s.scene->bounds(), s.field->dMin(), s.field->dMax());
    model.mode = "full";
    model.scene = s.scene->name();
    model.sceneFingerprint = s.scene->fingerprint();
    const std::string path = dir.path("m.hnt");
    model.save(path);
    const TimeField original(model);
    const auto loaded = TimeField::load(path);
    EXPECT_EQ(loaded->model().mode, "full");
    EXPECT_EQ(loaded->model().sceneFingerprint, s.scene->fingerprint());
    EXPECT_TRUE(loaded->model().fitsScene(*s.scene));
    EXPECT_FALSE(loaded->model().fitsScene(*loadScene("gen:rooms2d?rows=2&cols=2&seed=9")));
    const Eigen::MatrixXd A = (Eigen::MatrixXd::Random(2, 700).array() + 1) * 9,
                          B = (Eigen::MatrixXd::Random(2, 700).array() + 1) * 9;
    const Eigen::VectorXd t2 = expectSameOutputs(original, *loaded, A, B);
    EXPECT_NEAR(loaded->time(A.col(3), B.col(3)), t2[3], 1e-5 * t2[3]);  // one column takes another kernel
    EXPECT_THROW(loaded->time(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), ArgumentError);
    EXPECT_THROW(loaded->time(Eigen::Vector2d(std::nan(""), 1), Eigen::Vector2d::Zero()), ArgumentError);

    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes[bytes.size() - 20] ^= 1;
    std::ofstream(dir.path("corrupt.hnt"), std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    EXPECT_THROW(TimeField::load(dir.path("corrupt.hnt")), FileError);
    std::ofstream(dir.path("short.hnt"), std::ios::binary).write(bytes.data(), 30);
    EXPECT_THROW(TimeField::load(dir.path("short.hnt")), FileError);
    EXPECT_THROW(TimeField::load(dir.file("roadmap.hnt", "HNTRMAP1 not a model")), FileError);
    // Not files at all: refused before a byte is read (a directory; /dev/zero would read forever).
    EXPECT_THROW(TimeField::load(dir.root().string()), FileError);
    EXPECT_THROW(TimeField::load("/dev/zero"), FileError);
    // A header claiming a payload far beyond the file: refused by its size, not by reading.
    std::vector<char> claims = bytes;
    const std::uint64_t huge = std::uint64_t{1} << 40;
    std::memcpy(claims.data() + 12, &huge, sizeof huge);
    std::ofstream(dir.path("claims.hnt"), std::ios::binary)
        .write(claims.data(), static_cast<std::streamsize>(claims.size()));
    EXPECT_THROW(TimeField::load(dir.path("claims.hnt")), FileError);
    EXPECT_THROW(evaluateField(*loaded, SpeedField(loadScene("gen:rooms2d?rows=3&cols=2&seed=1")), 10, 2),
                 ArgumentError);
}
