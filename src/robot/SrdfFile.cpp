#include <tinyxml.h>

#include <filesystem>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "util/Utf8.h"

// What the robot layer reads from an SRDF: disabled collision pairs and virtual joints.
namespace ompl_hnt
{
    namespace
    {
        /** The SRDF's <robot> element, in \e doc. */
        const TiXmlElement& srdfRoot(TiXmlDocument& doc, const std::string& path)
        {
            if (!std::filesystem::is_regular_file(path))
                throw FileError(path, "SRDF file not found");
            checkUtf8File(path);
            if (!doc.LoadFile(path))
                throw FileError(path, std::string("not XML: ") + doc.ErrorDesc(), doc.ErrorRow());
            const TiXmlElement* robot = doc.RootElement();
            if (!robot || std::string(robot->Value()) != "robot")
                throw FileError(path, "no <robot> root element");
            return *robot;
        }
    }  // namespace

    std::vector<std::pair<std::string, std::string>> loadDisabledCollisions(const std::string& path)
    {
        TiXmlDocument doc;
        const TiXmlElement& robot = srdfRoot(doc, path);
        std::vector<std::pair<std::string, std::string>> pairs;
        for (const TiXmlElement* e = robot.FirstChildElement("disable_collisions"); e;
             e = e->NextSiblingElement("disable_collisions"))
        {
            const char *a = e->Attribute("link1"), *b = e->Attribute("link2");
            if (!a || !b)
                throw FileError(path, "disable_collisions without link1 and link2", e->Row());
            pairs.emplace_back(a, b);
        }
        return pairs;
    }

    std::vector<SrdfVirtualJoint> loadVirtualJoints(const std::string& path)
    {
        TiXmlDocument doc;
        const TiXmlElement& robot = srdfRoot(doc, path);
        std::vector<SrdfVirtualJoint> joints;
        for (const TiXmlElement* e = robot.FirstChildElement("virtual_joint"); e;
             e = e->NextSiblingElement("virtual_joint"))
        {
            const char *name = e->Attribute("name"), *type = e->Attribute("type"),
                       *parent = e->Attribute("parent_frame"), *child = e->Attribute("child_link");
            if (!name || !type || !parent || !child)
                throw FileError(path, "virtual_joint without name, type, parent_frame and child_link",
                                e->Row());
            const std::string kind = type;
            if (kind != "fixed" && kind != "planar" && kind != "floating")
                throw FileError(path,
                                "virtual_joint '" + std::string(name) + "': type '" + kind +
                                    "' is none of fixed, planar, floating",
                                e->Row());
            joints.push_back({name, kind, parent, child, e->Row()});
        }
        return joints;
    }
}  // namespace ompl_hnt
