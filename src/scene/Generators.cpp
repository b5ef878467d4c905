#include "ompl_hnt/scene/Generators.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <type_traits>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Parse.h"

namespace ompl_hnt
{
    namespace
    {
        // std's distributions differ between standard libraries; drawing by hand keeps "same seed, same
        // scene" true everywhere.
        class Random
        {
          public:
            explicit Random(std::uint32_t seed) : engine_(seed) {}
            double uniform(double lo, double hi)
            {
                return lo + (hi - lo) * (static_cast<double>(engine_()) / 4294967296.0);
            }
            int integer(int lo, int hi)
            {
                return lo + static_cast<int>(engine_() % static_cast<std::uint32_t>(hi - lo + 1));
            }
            bool chance(double p) { return uniform(0.0, 1.0) < p; }

          private:
            std::mt19937 engine_;
        };

        struct Rect
        {
            double x0, y0, x1, y1;

            bool near(const Rect& o, double gap) const
            {
                return x0 - gap < o.x1 && o.x0 - gap < x1 && y0 - gap < o.y1 && o.y0 - gap < y1;
            }
            Eigen::Vector2d center() const { return {0.5 * (x0 + x1), 0.5 * (y0 + y1)}; }
            Eigen::Vector2d size() const { return {x1 - x0, y1 - y0}; }
        };

        struct Layout
        {
            int rows, cols;
            double room, door, wall;

            double width() const { return cols * room; }
            double height() const { return rows * room; }
            // A room's free interior, shrunk by the walls and by a door's width so that furniture always
            // leaves a free ring along the walls that joins all the doors.
            Rect interior(int row, int col) const
            {
                const double inset = wall + door;
                return {col * room + inset, row * room + inset, (col + 1) * room - inset,
                        (row + 1) * room - inset};
            }
        };

        struct WallPlan
        {
            std::vector<Rect> solid;  ///< wall pieces
            std::vector<Rect> doors;  ///< openings in inner walls
        };

        struct Piece
        {
            Rect footprint;
            bool disc;
        };

        // One inner wall between two rooms, along x (horizontal) or y, centred on the line `at`,
        // spanning [from, to]; one door, a second with probability 0.3.
        void planInnerWall(const Layout& l, bool horizontal, double at, double from, double to, Random& rng,
                           WallPlan& plan)
        {
            const double lo = from + 0.5 * l.wall + l.door, hi = to - 0.5 * l.wall - l.door;
            std::vector<double> centers{rng.uniform(lo, hi)};
            if (rng.chance(0.3))
            {
                const double second = rng.uniform(lo, hi);
                if (std::abs(second - centers[0]) > 2.0 * l.door)
                    centers.push_back(second);
            }
            std::sort(centers.begin(), centers.end());
            auto span = [&](double a, double b)
            {
                const double h = 0.5 * l.wall;
                return horizontal ? Rect{a, at - h, b, at + h} : Rect{at - h, a, at + h, b};
            };
            double start = from;
            for (double c : centers)
            {
                plan.solid.push_back(span(start, c - 0.5 * l.door));
                plan.doors.push_back(span(c - 0.5 * l.door, c + 0.5 * l.door));
                start = c + 0.5 * l.door;
            }
            plan.solid.push_back(span(start, to));
        }

        WallPlan planWalls(const Layout& l, Random& rng)
        {
            WallPlan plan;
            const double w = l.width(), h = l.height(), t = l.wall;
            plan.solid = {{0, 0, w, t}, {0, h - t, w, h}, {0, 0, t, h}, {w - t, 0, w, h}};
            for (int c = 1; c < l.cols; ++c)
                for (int r = 0; r < l.rows; ++r)
                    planInnerWall(l, false, c * l.room, r * l.room, (r + 1) * l.room, rng, plan);
            for (int r = 1; r < l.rows; ++r)
                for (int c = 0; c < l.cols; ++c)
                    planInnerWall(l, true, r * l.room, c * l.room, (c + 1) * l.room, rng, plan);
            return plan;
        }

        // Up to `maxPieces` boxes and discs per room, each a door's width from the walls and from the
        // others (and from `keepOut`), so the free space stays one component.
        std::vector<Piece> planFurniture(const Layout& l, int maxPieces, Random& rng,
                                         const std::vector<Rect>& keepOut)
        {
            std::vector<Piece> pieces;
            for (int r = 0; r < l.rows; ++r)
                for (int c = 0; c < l.cols; ++c)
                {
                    const Rect in = l.interior(r, c);
                    const int count = rng.integer(0, maxPieces);
                    std::vector<Rect> taken = keepOut;
                    for (int k = 0, placed = 0; k < 20 * count && placed < count; ++k)
                    {
                        const bool disc = rng.chance(0.5);
                        const double hx =
                            disc ? rng.uniform(0.05, 0.12) * l.room : rng.uniform(0.05, 0.15) * l.room;
                        const double hy = disc ? hx : rng.uniform(0.05, 0.15) * l.room;
                        if (in.x1 - in.x0 <= 2 * hx || in.y1 - in.y0 <= 2 * hy)
                            continue;
                        const double x = rng.uniform(in.x0 + hx, in.x1 - hx),
                                     y = rng.uniform(in.y0 + hy, in.y1 - hy);
                        const Rect footprint{x - hx, y - hy, x + hx, y + hy};
                        if (std::any_of(taken.begin(), taken.end(),
                                        [&](const Rect& o) { return footprint.near(o, l.door); }))
                            continue;
                        taken.push_back(footprint);
                        pieces.push_back({footprint, disc});
                        ++placed;
                    }
                }
            return pieces;
        }

        std::string number(double value)
        {
            std::ostringstream text;
            text << value;
            return text.str();
        }

        // "key=value" as the user would write it in the spec.
        std::string given(const char* key, double value)
        {
            return std::string(key) + '=' + number(value);
        }

        void checkLayout(const Layout& l, int furniture, double radius, const std::string& name)
        {
            auto require = [&](bool ok, const std::string& what)
            {
                if (!ok)
                    throw ArgumentError(name + ": " + what);
            };
            require(l.rows >= 1 && l.rows <= 64 && l.cols >= 1 && l.cols <= 64,
                    "rows and cols must be in [1, 64] (" + given("rows", l.rows) + ", " +
                        given("cols", l.cols) + ")");
            require(l.wall > 0 && std::isfinite(l.wall), "wall must be > 0 (" + given("wall", l.wall) + ")");
            require(l.door > 0 && std::isfinite(l.door), "door must be > 0 (" + given("door", l.door) + ")");
            // A door fits between the walls it meets, and a room keeps an interior inside its walls and the
            // free ring of a door's width along them.
            require(
                std::isfinite(l.room) && l.room >= l.wall + 3.0 * l.door && l.room > 2.0 * (l.wall + l.door),
                given("room", l.room) + " is too small for " + given("wall", l.wall) + " and " +
                    given("door", l.door) +
                    ": room must be at least wall + 3 x door = " + number(l.wall + 3.0 * l.door) +
                    " and more than 2 x (wall + door) = " + number(2.0 * (l.wall + l.door)));
            require(l.room <= 1e4, "room must be <= 10000 (" + given("room", l.room) + ")");
            require(furniture >= 0 && furniture <= 20,
                    "furniture must be in [0, 20] (" + given("furniture", furniture) + ")");
            require(radius >= 0 && 2.0 * radius < l.door && 2.0 * radius < l.wall + l.door,
                    "radius must be >= 0 and leave the doors passable (2 x radius < door): " +
                        given("radius", radius) + " with " + given("door", l.door));
        }

        Obstacle box2d(const Rect& r)
        {
            return Obstacle::box({r.center().x(), r.center().y(), 0.0}, {r.size().x(), r.size().y(), 0.0});
        }

        Obstacle box3d(const Rect& r, double z0, double z1)
        {
            return Obstacle::box({r.center().x(), r.center().y(), 0.5 * (z0 + z1)},
                                 {r.size().x(), r.size().y(), z1 - z0});
        }

        // ---- spec parsing -------------------------------------------------------------------------

        using Setter = std::function<void(const std::string&)>;

        template <typename T>
        Setter field(T& target, const std::string& generator, const std::string& key)
        {
            return [&target, generator, key](const std::string& text)
            {
                const std::optional<double> value = parseNumber(text);
                const bool integral = !std::is_floating_point<T>::value;
                if (!value || (integral && (*value != std::floor(*value) || *value < 0 ||
                                            *value > static_cast<double>(std::numeric_limits<T>::max()))))
                    throw ArgumentError(generator + ": parameter '" + key + "' must be " +
                                        (integral ? "a non-negative integer" : "a number") + ", got '" +
                                        text + "'");
                target = static_cast<T>(*value);
            };
        }

        std::map<std::string, Setter> layoutFields(LayoutOptions& o, const std::string& generator)
        {
            return {{"rows", field(o.rows, generator, "rows")},
                    {"cols", field(o.cols, generator, "cols")},
                    {"seed", field(o.seed, generator, "seed")},
                    {"room", field(o.room, generator, "room")},
                    {"door", field(o.door, generator, "door")},
                    {"wall", field(o.wall, generator, "wall")},
                    {"furniture", field(o.furniture, generator, "furniture")},
                    {"radius", field(o.radius, generator, "radius")}};
        }

        void applyParameters(const std::string& generator, const std::string& query,
                             const std::map<std::string, Setter>& setters)
        {
            std::map<std::string, bool> seen;
            std::size_t start = 0;
            while (start < query.size())
            {
                const std::size_t end = std::min(query.find('&', start), query.size());
                const std::string item = query.substr(start, end - start);
                start = end + 1;
                if (item.empty())
                    continue;
                const std::size_t eq = item.find('=');
                const std::string key = item.substr(0, eq);
                const auto it = setters.find(key);
                if (it == setters.end())
                {
                    std::string known;
                    for (const auto& s : setters)
                        known += (known.empty() ? "" : ", ") + s.first;
                    throw ArgumentError(generator + ": unknown parameter '" + key + "' (known: " + known +
                                        ")");
                }
                if (eq == std::string::npos)
                    throw ArgumentError(generator + ": parameter '" + key + "' needs a value (" + key +
                                        "=...)");
                if (seen[key])
                    throw ArgumentError(generator + ": parameter '" + key + "' given twice");
                seen[key] = true;
                it->second(item.substr(eq + 1));
            }
        }
    }  // namespace

    std::shared_ptr<const Scene> generateRooms2D(const Rooms2DOptions& o, const std::string& name)
    {
        const Layout layout{o.rows, o.cols, o.room, o.door, o.wall};
        checkLayout(layout, o.furniture, o.radius, name);
        Random rng(o.seed);
        const WallPlan walls = planWalls(layout, rng);
        std::vector<Obstacle> obstacles;
        for (const Rect& r : walls.solid)
            obstacles.push_back(box2d(r));
        for (const Piece& p : planFurniture(layout, o.furniture, rng, {}))
            obstacles.push_back(
                p.disc ? Obstacle::sphere({p.footprint.center().x(), p.footprint.center().y(), 0.0},
                                          0.5 * p.footprint.size().x())
                       : box2d(p.footprint));
        Bounds bounds(Eigen::Vector2d::Zero(), Eigen::Vector2d(layout.width(), layout.height()));
        return std::make_shared<Scene>(name, std::move(bounds),
                                       std::make_shared<CollisionWorld>(2, std::move(obstacles)),
                                       std::make_shared<PointRobot>(2, o.radius));
    }

    std::shared_ptr<const Scene> generateBuilding3D(const Building3DOptions& o, const std::string& name)
    {
        const Layout layout{o.rows, o.cols, o.room, o.door, o.wall};
        checkLayout(layout, o.furniture, o.radius, name);
        if (o.floors < 1 || o.floors > 16)
            throw ArgumentError(name + ": floors must be in [1, 16] (" + given("floors", o.floors) + ")");
        if (!(o.slab > 0) || !std::isfinite(o.storey) || !(o.storey > 2.0 * o.slab + 2.0 * o.radius + o.door))
            throw ArgumentError(name +
                                ": storey must exceed 2 x slab + 2 x radius + door, and slab must be > 0 (" +
                                given("storey", o.storey) + ", " + given("slab", o.slab) + ", " +
                                given("door", o.door) + ", " + given("radius", o.radius) + ")");
        Random rng(o.seed);
        std::vector<Obstacle> obstacles;
        std::vector<Rect> holeBelow(static_cast<std::size_t>(o.floors));  // opening in each floor's slab
        for (int f = 1; f < o.floors; ++f)
        {
            const Rect in = layout.interior(rng.integer(0, o.rows - 1), rng.integer(0, o.cols - 1));
            const double side = std::min({0.35 * o.room, 2.5, in.x1 - in.x0, in.y1 - in.y0});
            const double x = rng.uniform(in.x0, in.x1 - side), y = rng.uniform(in.y0, in.y1 - side);
            const Rect hole{x, y, x + side, y + side};
            holeBelow[static_cast<std::size_t>(f)] = hole;
            const double z0 = f * o.storey - 0.5 * o.slab, z1 = f * o.storey + 0.5 * o.slab;
            const double w = layout.width(), h = layout.height();
            for (const Rect& piece : {Rect{0, 0, hole.x0, h}, Rect{hole.x1, 0, w, h},
                                      Rect{hole.x0, 0, hole.x1, hole.y0}, Rect{hole.x0, hole.y1, hole.x1, h}})
                obstacles.push_back(box3d(piece, z0, z1));
        }
        for (int f = 0; f < o.floors; ++f)
        {
            const double floorTop = f * o.storey + (f > 0 ? 0.5 * o.slab : 0.0);
            const double ceiling = (f + 1) * o.storey - (f + 1 < o.floors ? 0.5 * o.slab : 0.0);
            const double doorTop = floorTop + 0.75 * (ceiling - floorTop);
            const WallPlan walls = planWalls(layout, rng);
            for (const Rect& r : walls.solid)
                obstacles.push_back(box3d(r, floorTop, ceiling));
            for (const Rect& r : walls.doors)
                obstacles.push_back(box3d(r, doorTop, ceiling));
            const std::vector<Rect> keepOut =
                f > 0 ? std::vector<Rect>{holeBelow[static_cast<std::size_t>(f)]} : std::vector<Rect>{};
            for (const Piece& p : planFurniture(layout, o.furniture, rng, keepOut))
            {
                const double top = floorTop + rng.uniform(0.15, 0.45) * o.storey;
                const Eigen::Vector2d c = p.footprint.center();
                obstacles.push_back(p.disc ? Obstacle::cylinder({c.x(), c.y(), 0.5 * (floorTop + top)},
                                                                0.5 * p.footprint.size().x(), top - floorTop)
                                           : box3d(p.footprint, floorTop, top));
            }
        }
        Bounds bounds(Eigen::Vector3d::Zero(),
                      Eigen::Vector3d(layout.width(), layout.height(), o.floors * o.storey));
        return std::make_shared<Scene>(name, std::move(bounds),
                                       std::make_shared<CollisionWorld>(3, std::move(obstacles)),
                                       std::make_shared<PointRobot>(3, o.radius));
    }

    std::shared_ptr<const Scene> generateScene(const std::string& spec)
    {
        const std::string body = spec.rfind("gen:", 0) == 0 ? spec.substr(4) : spec;
        const std::size_t q = body.find('?');
        const std::string generator = "gen:" + body.substr(0, q);
        const std::string query = q == std::string::npos ? "" : body.substr(q + 1);
        if (generator == "gen:rooms2d")
        {
            Rooms2DOptions o;
            applyParameters(generator, query, layoutFields(o, generator));
            return generateRooms2D(o, spec);
        }
        if (generator == "gen:building3d")
        {
            Building3DOptions o;
            auto fields = layoutFields(o, generator);
            fields.emplace("floors", field(o.floors, generator, "floors"));
            fields.emplace("storey", field(o.storey, generator, "storey"));
            fields.emplace("slab", field(o.slab, generator, "slab"));
            applyParameters(generator, query, fields);
            return generateBuilding3D(o, spec);
        }
        throw ArgumentError("unknown generator '" + generator + "' (known: gen:rooms2d, gen:building3d)");
    }
}  // namespace ompl_hnt
