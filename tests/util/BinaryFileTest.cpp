#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/BinaryFile.h"

using namespace ompl_hnt;

namespace
{
    constexpr char kMagic[9] = "TESTFIL1";

    void expectRefused(const std::string& path, std::uint32_t version, const std::string& why)
    {
        try
        {
            BinaryReader r(path, kMagic, version, "test file");
            r.get<double>();
            r.getArray<std::int32_t>();
            r.getString();
            r.expectEnd();
            ADD_FAILURE() << why << ": accepted";
        }
        catch (const FileError& e)
        {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << why << ": " << e.what();
        }
    }
}  // namespace

TEST(BinaryFile, ReadsBackWhatWasWritten)
{
    test::TempDir dir;
    const std::vector<std::int32_t> values{3, -1, 7};
    BinaryWriter w;
    w.put(2.5);
    w.putArray(values.data(), values.size());
    w.putString("a name");
    w.save(dir.path("f.bin"), kMagic, 3);

    BinaryReader r(dir.path("f.bin"), kMagic, 3, "test file", 2);
    EXPECT_EQ(r.version(), 3u);
    EXPECT_EQ(r.get<double>(), 2.5);
    EXPECT_EQ(r.getArray<std::int32_t>(), values);
    EXPECT_EQ(r.getString(), "a name");
    EXPECT_NO_THROW(r.expectEnd());
}

TEST(BinaryFile, RefusesEveryTruncationByteFlipForeignMagicAndOtherVersion)
{
    test::TempDir dir;
    const std::vector<std::int32_t> values{1, 2, 3, 4};
    BinaryWriter w;
    w.put(1.0);
    w.putArray(values.data(), values.size());
    w.putString("x");
    const std::string good = dir.path("good.bin");
    w.save(good, kMagic, 1);
    const std::string text = test::fileBytes(good);

    for (std::size_t n = 0; n < text.size(); ++n)
        expectRefused(dir.file("cut.bin", text.substr(0, n)), 1, "truncated to " + std::to_string(n));
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        std::string flipped = text;
        flipped[i] = static_cast<char>(flipped[i] ^ 0x40);
        expectRefused(dir.file("flip.bin", flipped), 1, "byte " + std::to_string(i) + " flipped");
    }
    expectRefused(good, 2, "another version");
    std::string foreign = text;
    foreign.replace(0, 8, "OTHERFIL");
    expectRefused(dir.file("foreign.bin", foreign), 1, "foreign magic");
    expectRefused(dir.file("extra.bin", text + "trailing"), 1, "trailing bytes");
    expectRefused(dir.root().string(), 1, "a directory");
    expectRefused(dir.path("missing.bin"), 1, "a missing file");
}

TEST(BinaryFile, ChecksAnArraysCountAgainstThePayloadBeforeAllocating)
{
    test::TempDir dir;
    BinaryWriter w;
    w.put<std::uint64_t>(std::uint64_t{1} << 60);  // an array count no payload holds
    w.save(dir.path("huge.bin"), kMagic, 1);
    BinaryReader r(dir.path("huge.bin"), kMagic, 1, "test file");
    EXPECT_THROW(r.getArray<double>(), FileError);
}
