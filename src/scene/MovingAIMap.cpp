#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt
{
    namespace
    {
        bool isFreeCell(char c)
        {
            return c == '.' || c == 'G' || c == 'S';
        }

        /** \e c for a message: 'c' when printable, else its byte value as 0xNN. */
        std::string shown(char c)
        {
            const auto byte = static_cast<unsigned char>(c);
            if (std::isprint(byte))
                return std::string("'") + c + "'";
            char hex[8];
            std::snprintf(hex, sizeof(hex), "0x%02x", byte);
            return hex;
        }

        /** The format's cells: passable . G S, blocked @ O T W. */
        bool isCell(char c)
        {
            return isFreeCell(c) || c == '@' || c == 'O' || c == 'T' || c == 'W';
        }

        struct LineReader
        {
            std::istream& in;
            const std::string& path;
            int number = 0;

            bool next(std::string& line)
            {
                if (!std::getline(in, line))
                    return false;
                ++number;
                if (!line.empty() && line.back() == '\r')
                    line.pop_back();
                return true;
            }

            std::string expect(const std::string& what)
            {
                std::string line;
                if (!next(line))
                    throw FileError(path, "unexpected end of file, expected " + what, number + 1);
                return line;
            }
        };

        int headerValue(LineReader& reader, const std::string& key)
        {
            const std::string line = reader.expect("'" + key + " N'");
            std::istringstream fields(line);
            std::string name, extra;
            long value = 0;
            if (!(fields >> name >> value) || name != key || (fields >> extra))
                throw FileError(reader.path, "expected '" + key + " N', got '" + line + "'", reader.number);
            if (value <= 0 || value > 100000)
                throw FileError(reader.path, key + " must be between 1 and 100000", reader.number);
            return static_cast<int>(value);
        }

        std::shared_ptr<const OccupancyGrid> readGrid(const std::string& path)
        {
            std::ifstream in(path);
            if (!in)
                throw FileError(path, "cannot open map file");
            LineReader reader{in, path};
            const std::string type = reader.expect("'type octile'");
            if (type != "type octile")
                throw FileError(path, "not a Moving AI map: first line must be 'type octile'", 1);
            const int height = headerValue(reader, "height");
            const int width = headerValue(reader, "width");
            if (reader.expect("'map'") != "map")
                throw FileError(path, "expected 'map'", reader.number);
            // Rows are read before they are stored: a header that claims more than the file holds stops at
            // its end instead of allocating the claimed size.
            std::vector<std::uint8_t> blocked;
            for (int row = 0; row < height; ++row)
            {
                const std::string line = reader.expect(std::to_string(height) + " map rows");
                if (static_cast<int>(line.size()) != width)
                    throw FileError(path,
                                    "map row has " + std::to_string(line.size()) + " cells, width is " +
                                        std::to_string(width),
                                    reader.number);
                for (int col = 0; col < width; ++col)
                {
                    if (!isCell(line[col]))
                        throw FileError(path,
                                        "column " + std::to_string(col + 1) + ": " + shown(line[col]) +
                                            " is not a map cell (. G S free, @ O T W blocked)",
                                        reader.number);
                    blocked.push_back(!isFreeCell(line[col]));
                }
            }
            std::string rest;
            while (reader.next(rest))
                if (rest.find_first_not_of(" \t") != std::string::npos)
                    throw FileError(path, "more map rows than height " + std::to_string(height),
                                    reader.number);
            return std::make_shared<OccupancyGrid>(width, height, std::move(blocked));
        }
    }  // namespace

    std::shared_ptr<const Scene> loadMovingAIMap(const std::string& path, double robotRadius)
    {
        auto grid = readGrid(path);
        std::vector<Obstacle> obstacles;
        for (const auto& r : grid->mergeBlocked())
            obstacles.push_back(
                Obstacle::box(Eigen::Vector3d(r.col + 0.5 * r.width, r.row + 0.5 * r.height, 0.0),
                              Eigen::Vector3d(r.width, r.height, 0.0)));
        Bounds bounds(Eigen::Vector2d::Zero(), Eigen::Vector2d(grid->width(), grid->height()));
        return std::make_shared<Scene>(path, std::move(bounds),
                                       std::make_shared<CollisionWorld>(2, std::move(obstacles)),
                                       std::make_shared<PointRobot>(2, robotRadius), std::move(grid));
    }
}  // namespace ompl_hnt
