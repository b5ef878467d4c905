#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/AtomicFile.h"

using namespace ompl_hnt;

namespace
{
    std::size_t filesIn(const std::filesystem::path& dir)
    {
        return static_cast<std::size_t>(
            std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()));
    }
}  // namespace

TEST(AtomicFile, ReplacesTheFileOnlyWhenTheWriterSucceeds)
{
    test::TempDir dir;
    const std::string path = dir.file("out.txt", "old");
    writeStreamAtomically(path, [](std::ostream& out) { out << "new"; });
    EXPECT_EQ(test::fileBytes(path), "new");

    EXPECT_THROW(writeStreamAtomically(path,
                                       [](std::ostream& out)
                                       {
                                           out << "half";
                                           throw std::runtime_error("writer failed");
                                       }),
                 std::exception);
    EXPECT_EQ(test::fileBytes(path), "new");
    EXPECT_EQ(filesIn(dir.root()), 1u) << "the temporary file is removed";

    writeFileAtomically(path, [](const std::string& temp) { std::ofstream(temp) << "by path"; });
    EXPECT_EQ(test::fileBytes(path), "by path");
    EXPECT_EQ(filesIn(dir.root()), 1u);
}

TEST(AtomicFile, RemovesTheTemporariesOfKilledWritersButNotOfLiveOnes)
{
    test::TempDir dir;
    const std::string path = dir.file("model.hnt", "old");
    const std::string killed = dir.file("model.hnt.tmp-4194305-0", "half");  // above Linux's largest pid
    const std::string live = dir.file("model.hnt.tmp-" + std::to_string(::getpid()) + "-999", "writing");
    const std::string other = dir.file("other.hnt.tmp-4194305-0", "not ours");
    writeStreamAtomically(path, [](std::ostream& out) { out << "new"; });
    EXPECT_EQ(test::fileBytes(path), "new");
    EXPECT_FALSE(std::filesystem::exists(killed));
    EXPECT_TRUE(std::filesystem::exists(live));
    EXPECT_TRUE(std::filesystem::exists(other));
}

TEST(AtomicFile, AMissingDirectoryIsAFileErrorNamingThePath)
{
    test::TempDir dir;
    const std::string path = dir.path("no/such/dir/out.txt");
    try
    {
        writeStreamAtomically(path, [](std::ostream& out) { out << "x"; });
        FAIL() << "wrote into a missing directory";
    }
    catch (const FileError& e)
    {
        EXPECT_NE(std::string(e.what()).find("out.txt"), std::string::npos) << e.what();
    }
}
