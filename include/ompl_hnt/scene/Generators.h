#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief What both building generators share: a rows x cols grid of square rooms inside outer
        walls; every inner wall has one door, sometimes two; furniture (boxes, discs) keeps at least a
        door's width from walls and from each other, so all free space is one component. */
    struct LayoutOptions
    {
        int rows = 3;
        int cols = 3;
        std::uint32_t seed = 1;
        double room = 10.0;   ///< side of a room
        double door = 2.0;    ///< door width
        double wall = 0.4;    ///< wall thickness
        int furniture = 3;    ///< at most this many pieces per room
        double radius = 0.0;  ///< robot radius
    };

    /** \brief A 2D building (gen:rooms2d). Same options, same scene. */
    struct Rooms2DOptions : LayoutOptions
    {
    };

    /** \brief A 3D building of \e floors storeys (gen:building3d), each a grid of rooms with doors (and
        lintels above them) and furniture standing on the floor, with one opening in every slab between
        storeys so that all floors connect, like an indoor scan of a multi-floor house. */
    struct Building3DOptions : LayoutOptions
    {
        Building3DOptions()
        {
            rows = 2;
            cols = 2;
            room = 8.0;
            door = 1.5;
            wall = 0.3;
        }
        int floors = 2;
        double storey = 3.0;  ///< floor-to-floor height
        double slab = 0.3;    ///< floor slab thickness
    };

    /** \brief Throws ArgumentError on options that cannot make a connected building. */
    std::shared_ptr<const Scene> generateRooms2D(const Rooms2DOptions& options,
                                                 const std::string& name = "gen:rooms2d");
    std::shared_ptr<const Scene> generateBuilding3D(const Building3DOptions& options,
                                                    const std::string& name = "gen:building3d");

    /** \brief Parses "gen:rooms2d?rows=3&cols=3&seed=1" or "gen:building3d?floors=2&..." (keys are the
        option names above) and generates it. Unknown generators or keys and malformed values throw
        ArgumentError naming them. */
    std::shared_ptr<const Scene> generateScene(const std::string& spec);
}  // namespace ompl_hnt
