#include "ompl_hnt/roadmap/SphereRoadmap.h"

#include <cmath>

#include "SphereRoadmapGraph.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/BinaryFile.h"

// The roadmap's file: scene name, bounds and speed parameters (checked at load), nodes, edges, statistics.
namespace ompl_hnt
{
    namespace
    {
        constexpr char kMagic[9] = "HNTRMAP1";
        // 2: statistics field by field, the bridge phase's included; 3: the scene's fingerprint
        constexpr std::uint32_t kVersion = 3;

        SphereRoadmap::BuildStats readStats(BinaryReader& r)
        {
            SphereRoadmap::BuildStats s;
            s.samples = r.get<std::uint64_t>();
            s.covered = r.get<std::uint64_t>();
            s.tooClose = r.get<std::uint64_t>();
            s.budgetReached = r.get<std::uint8_t>() != 0;
            s.seconds = r.get<double>();
            s.bridgeSamples = r.get<std::uint64_t>();
            s.bridges = r.get<std::uint64_t>();
            return s;
        }

        // Format 1 stored the statistics as a raw struct without the bridge phase's counts.
        SphereRoadmap::BuildStats readFormat1Stats(BinaryReader& r)
        {
            struct Format1
            {
                std::size_t samples, covered, tooClose;
                bool budgetReached;
                double seconds;
            };
            const auto old = r.get<Format1>();
            SphereRoadmap::BuildStats s;
            s.samples = old.samples;
            s.covered = old.covered;
            s.tooClose = old.tooClose;
            s.budgetReached = old.budgetReached;
            s.seconds = old.seconds;
            return s;
        }
    }  // namespace

    void SphereRoadmap::save(const std::string& path) const
    {
        const Scene& scene = field_->scene();
        BinaryWriter w;
        w.putString(scene.name());
        w.put<std::uint64_t>(sceneFingerprint_);
        w.put<std::uint32_t>(static_cast<std::uint32_t>(dimension()));
        w.putArray(scene.bounds().lo().data(), dimension());
        w.putArray(scene.bounds().hi().data(), dimension());
        w.put(field_->dMin());
        w.put(field_->dMax());
        w.putArray(centers_.data(), static_cast<std::size_t>(centers_.size()));
        w.putArray(radii_.data(), size());
        w.putArray(edges_.data(), edges_.size());
        w.put<std::uint64_t>(stats_.samples);
        w.put<std::uint64_t>(stats_.covered);
        w.put<std::uint64_t>(stats_.tooClose);
        w.put<std::uint8_t>(stats_.budgetReached);
        w.put(stats_.seconds);
        w.put<std::uint64_t>(stats_.bridgeSamples);
        w.put<std::uint64_t>(stats_.bridges);
        w.save(path, kMagic, kVersion);
    }

    std::shared_ptr<const SphereRoadmap> SphereRoadmap::load(const std::string& path,
                                                             std::shared_ptr<const SpeedField> field,
                                                             bool allowOtherScene)
    {
        BinaryReader r(path, kMagic, kVersion, "roadmap", 1);
        const Scene& scene = field->scene();
        const std::string name = r.getString();
        const std::uint64_t sceneFingerprint = r.version() >= 3 ? r.get<std::uint64_t>() : 0;
        const auto d = r.get<std::uint32_t>();
        if (d != scene.dimension())
            r.fail("built for a " + std::to_string(d) + "D scene ('" + name + "'), this scene is " +
                   std::to_string(scene.dimension()) + "D");
        auto lo = r.getArray<double>(d), hi = r.getArray<double>(d);
        if (lo.size() != d || hi.size() != d)
            r.fail("bounds of the wrong dimension");
        const bool sameBounds = [&]
        {
            try
            {
                const auto k = static_cast<Eigen::Index>(d);
                return scene.bounds().firstDifferingAxis(Bounds(Eigen::Map<Eigen::VectorXd>(lo.data(), k),
                                                                Eigen::Map<Eigen::VectorXd>(hi.data(), k))) <
                       0;
            }
            catch (const ArgumentError& e)
            {
                r.fail(e.what());
            }
        }();
        if (!sameBounds)
            r.fail("built for scene '" + name + "' whose bounds differ from this scene's");
        if (!allowOtherScene && sceneFingerprint != 0 && sceneFingerprint != scene.fingerprint())
            r.fail("built for scene '" + name + "', which is not '" + scene.name() +
                   "' (their obstacles or robot differ): build a roadmap for this scene, or allow another "
                   "scene's explicitly");
        const double dMin = r.get<double>(), dMax = r.get<double>();
        if (std::abs(dMin - field->dMin()) > 1e-12 * dMax || std::abs(dMax - field->dMax()) > 1e-12 * dMax)
            r.fail("built with speed parameters d_min " + std::to_string(dMin) + ", d_max " +
                   std::to_string(dMax) + ", not this field's");
        auto centers = r.getArray<double>();
        auto radii = r.getArray<double>();
        auto edges = r.getArray<Edge>();
        const BuildStats stats = r.version() == 1 ? readFormat1Stats(r) : readStats(r);
        r.expectEnd();
        const std::size_t n = radii.size();
        if (centers.size() != n * d || n == 0)
            r.fail("node arrays disagree");
        const Bounds& bounds = field->scene().bounds();
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!(radii[i] >= 0) || !std::isfinite(radii[i]))
                r.fail("node " + std::to_string(i) + " has radius " + std::to_string(radii[i]) +
                       " (a sphere needs a finite radius >= 0)");
            const Eigen::Map<const Eigen::VectorXd> center(centers.data() + i * d,
                                                           static_cast<Eigen::Index>(d));
            if (!bounds.contains(center))
                r.fail("node " + std::to_string(i) + " lies outside the scene's bounds");
        }
        for (const Edge& e : edges)
            if (e.a >= n || e.b >= n || !(e.time >= 0) || !std::isfinite(e.time))
                r.fail("edge " + std::to_string(e.a) + "-" + std::to_string(e.b) +
                       " refers to a missing node or has a time that is not finite and >= 0");
        std::shared_ptr<SphereRoadmap> roadmap(new SphereRoadmap(
            std::move(field), Eigen::Map<Eigen::MatrixXd>(centers.data(), d, static_cast<Eigen::Index>(n)),
            Eigen::Map<Eigen::VectorXd>(radii.data(), static_cast<Eigen::Index>(n))));
        roadmap->edges_ = std::move(edges);
        roadmap->stats_ = stats;
        roadmap->sceneFingerprint_ = sceneFingerprint;
        roadmap->finish();
        return roadmap;
    }
}  // namespace ompl_hnt
