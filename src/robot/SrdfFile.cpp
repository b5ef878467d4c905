#include <tinyxml.h>

#include <filesystem>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "util/Utf8.h"

// The SRDF's disabled collision pairs.
namespace ompl_hnt
{
    std::vector<std::pair<std::string, std::string>> loadDisabledCollisions(const std::string& path)
    {
        TiXmlDocument doc;
        if (!std::filesystem::is_regular_file(path))
            throw FileError(path, "SRDF file not found");
        checkUtf8File(path);
        if (!doc.LoadFile(path))
            throw FileError(path, std::string("not XML: ") + doc.ErrorDesc(), doc.ErrorRow());
        const TiXmlElement* robot = doc.RootElement();
        if (!robot || std::string(robot->Value()) != "robot")
            throw FileError(path, "no <robot> root element");
        std::vector<std::pair<std::string, std::string>> pairs;
        for (const TiXmlElement* e = robot->FirstChildElement("disable_collisions"); e;
             e = e->NextSiblingElement("disable_collisions"))
        {
            const char *a = e->Attribute("link1"), *b = e->Attribute("link2");
            if (!a || !b)
                throw FileError(path, "disable_collisions without link1 and link2", e->Row());
            pairs.emplace_back(a, b);
        }
        return pairs;
    }
}  // namespace ompl_hnt
