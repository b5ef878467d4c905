#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt::test
{
    /** A fresh directory under the system temp folder, removed with everything in it at scope end. */
    class TempDir
    {
      public:
        TempDir()
        {
            std::random_device rd;
            path_ = std::filesystem::temp_directory_path() / ("ompl_hnt_test_" + std::to_string(rd()));
            std::filesystem::create_directories(path_);
        }
        ~TempDir()
        {
            std::error_code ec;
            std::filesystem::remove_all(path_, ec);
        }
        std::string file(const std::string& name, const std::string& contents) const
        {
            const std::string p = (path_ / name).string();
            std::ofstream(p, std::ios::binary) << contents;
            return p;
        }
        std::string path(const std::string& name) const { return (path_ / name).string(); }
        const std::filesystem::path& root() const { return path_; }

      private:
        std::filesystem::path path_;
    };

    /** A Moving AI map file from rows of cells. */
    inline std::string mapText(const std::vector<std::string>& rows)
    {
        std::string text = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " +
                           std::to_string(rows.front().size()) + "\nmap\n";
        for (const auto& r : rows)
            text += r + "\n";
        return text;
    }

    /** The bytes of the file at \e path (empty where it cannot be read). */
    inline std::string fileBytes(const std::string& path)
    {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    /** Width and height from a PNG's IHDR chunk (big-endian, bytes 16 to 23). */
    inline std::pair<int, int> pngSize(const std::string& path)
    {
        std::ifstream in(path, std::ios::binary);
        unsigned char header[24] = {};
        in.read(reinterpret_cast<char*>(header), sizeof(header));
        auto number = [&](int at)
        { return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3]; };
        return {number(16), number(20)};
    }

    /** A scene from JSON text, written to \e dir. */
    inline std::shared_ptr<const Scene> jsonScene(const TempDir& dir, const std::string& json)
    {
        return loadSceneFile(dir.file("scene.json", json));
    }

    /** An ASCII STL of the unit square in the plane z = 0 (two triangles). */
    inline const char* unitPlateStl()
    {
        return R"(solid plate
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 1 1 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 1 0
  vertex 0 1 0
 endloop
endfacet
endsolid plate
)";
    }

    /** Expects \e load to throw a FileError whose message contains every fragment. */
    template <typename F>
    void expectFileError(F&& load, const std::vector<std::string>& fragments)
    {
        try
        {
            load();
            FAIL() << "no error";
        }
        catch (const FileError& e)
        {
            for (const auto& f : fragments)
                EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what() << " lacks " << f;
        }
    }

    /** The message of the \e E that \e f throws, or "(no error)". */
    template <typename E>
    std::string errorOf(const std::function<void()>& f)
    {
        try
        {
            f();
        }
        catch (const E& e)
        {
            return e.what();
        }
        return "(no error)";
    }
}  // namespace ompl_hnt::test
