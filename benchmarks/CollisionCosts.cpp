// What one collision query of an arm costs, FCL against the sphere model's closed forms, side by side in one
// process on the same configurations: a validity check (FCL's path answers it with a clearance), a clearance
// (what the exact motion check needs), a clearance with its gradient, the obstacle distance up to d_max (what
// the speed field asks, for roadmap edges and training pairs), and a certified 0.1 rad motion that starts
// near an obstacle (the exact motion validator's sphere tracing). VAMP's spherized UR5 and Panda in
// MotionBenchMaker's box scene, and Spot with its arm on a planar base among the TurtleBot3 house's boxes and
// meshes.
// Usage: ompl_hnt_collision_costs SHARED_DATA [--out PREFIX] [--rows DIR]   (writes PREFIX.json and
// PREFIX.md;
//        DIR: the configurations, for VAMP's side of the comparison, benchmarks/vamp_peer.sh)
#include <chrono>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/AtomicFile.h"

using namespace ompl_hnt;

namespace
{
    constexpr int kConfigurations = 20000;
    constexpr int kMotions = 500;
    constexpr double kMotion = 0.1;  // rad, the length of a certified motion

    /** Seconds per call of \e f over \e n calls. */
    double perCall(int n, const std::function<void(int)>& f)
    {
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < n; ++i)
            f(i);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / n;
    }

    struct Workload
    {
        std::vector<Eigen::VectorXd> configurations;
        std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> motions;  // from near an obstacle, 0.1 rad
    };

    Workload workload(const Scene& reference, const Bounds& bounds)
    {
        std::mt19937_64 random(11);
        auto uniform = [&]
        {
            Eigen::VectorXd q(bounds.dimension());
            for (Eigen::Index k = 0; k < q.size(); ++k)
                q[k] = std::uniform_real_distribution<double>(bounds.lo()[k], bounds.hi()[k])(random);
            return q;
        };
        Workload w;
        for (int i = 0; i < kConfigurations; ++i)
            w.configurations.push_back(uniform());
        std::normal_distribution<double> normal;
        while (static_cast<int>(w.motions.size()) < kMotions)
        {
            const Eigen::VectorXd q = uniform();
            const double c = reference.clearance(q);
            if (!(c > 0) || c > 0.05)  // free, within 5 cm of an obstacle or another link
                continue;
            Eigen::VectorXd step(q.size());
            for (Eigen::Index k = 0; k < q.size(); ++k)
                step[k] = normal(random);
            const Eigen::VectorXd to = q + kMotion * step.normalized();
            if (bounds.contains(to))
                w.motions.emplace_back(q, to);
        }
        return w;
    }

    /** Rows of \e configurations, one after the other, for the batched calls. */
    std::vector<double> rowsOf(const std::vector<Eigen::VectorXd>& configurations)
    {
        std::vector<double> rows;
        for (const auto& q : configurations)
            rows.insert(rows.end(), q.data(), q.data() + q.size());
        return rows;
    }

    /** \e rows (of \e d values) as text, "N D" first: what benchmarks/vamp/VampCollision.cc reads. */
    void writeRows(const std::string& path, const std::vector<double>& rows, std::size_t d)
    {
        writeStreamAtomically(path,
                              [&](std::ostream& out)
                              {
                                  out.precision(9);
                                  out << rows.size() / d << " " << d << "\n";
                                  for (std::size_t i = 0; i < rows.size(); ++i)
                                      out << rows[i] << ((i + 1) % d ? " " : "\n");
                              });
    }

    /** Nanoseconds per configuration of Robot::firstNotFree over \e rows in batches of \e batch (any order,
        as a motion's check asks), and how many batches hold a configuration not free. */
    std::pair<double, std::size_t> batchedCheck(const Scene& scene, const std::vector<double>& rows,
                                                std::size_t batch)
    {
        const std::size_t d = scene.dimension(), count = rows.size() / d;
        std::size_t blocked = 0;
        const double seconds = perCall(
            1,
            [&](int)
            {
                for (std::size_t i = 0; i + batch <= count; i += batch)
                    blocked += scene.robot().firstNotFree(scene.world(), &rows[i * d], batch, false) < batch;
            });
        return {1e9 * seconds / static_cast<double>(count / batch * batch), blocked};
    }

    /** The SIMD core (where the scene has one: a sphere model among primitives): one configuration and
        batches of them, free ones (no early exit) and uniform ones; certified motions as one batched
        boolean check; the discrete check at VAMP's 32 states per radian on the same motions. */
    nlohmann::json measureSimd(const Scene& scene, const Workload& w, const std::string& rowsPrefix,
                               double& sink)
    {
        nlohmann::json out;
        std::vector<Eigen::VectorXd> free;
        for (const auto& q : w.configurations)
            if (scene.isValid(q))
                free.push_back(q);
        const std::vector<double> uniformRows = rowsOf(w.configurations), freeRows = rowsOf(free);
        const std::size_t d = scene.dimension();
        if (!rowsPrefix.empty())
        {
            writeRows(rowsPrefix + ".free.rows", freeRows, d);
            writeRows(rowsPrefix + ".uniform.rows", uniformRows, d);
            std::string answers;  // each uniform configuration alone: free (1) or not (0)
            for (std::size_t i = 0; i < w.configurations.size(); ++i)
                answers += scene.robot().firstNotFree(scene.world(), &uniformRows[i * d], 1) == 1 ? '1' : '0';
            out["uniform_free"] = answers;
        }
        out["valid_one_us"] =
            1e6 * perCall(kConfigurations, [&](int i)
                          { sink += scene.robot().firstNotFree(scene.world(), &uniformRows[i * d], 1); });
        for (const std::size_t batch : {8, 16, 64})
        {
            const auto [freeNs, freeBlocked] = batchedCheck(scene, freeRows, batch);
            const auto [uniformNs, uniformBlocked] = batchedCheck(scene, uniformRows, batch);
            out["batches"].push_back({{"batch", batch},
                                      {"free_ns_per_configuration", freeNs},
                                      {"free_batches_blocked", freeBlocked},
                                      {"uniform_ns_per_configuration", uniformNs},
                                      {"uniform_batches_blocked", uniformBlocked}});
        }
        out["free_configurations"] = free.size();
        out["motion_us"] = 1e6 * perCall(kMotions,
                                         [&](int i)
                                         {
                                             const auto& [a, b] = w.motions[i];
                                             sink += scene.isSegmentValid(a, b);
                                         });
        const auto vamp = scene.withMotionCheck(MotionCheck::statesPerUnit(32));
        out["discrete_32_motion_us"] = 1e6 * perCall(kMotions,
                                                     [&](int i)
                                                     {
                                                         const auto& [a, b] = w.motions[i];
                                                         sink += vamp->isSegmentValid(a, b);
                                                     });
        return out;
    }

    nlohmann::json measure(const std::string& name, const std::string& urdf, const std::string& srdf,
                           const std::string& sceneName, const std::string& obstacles,
                           const std::string& rowsPrefix = "")
    {
        UrdfRobotOptions o;
        o.urdf = urdf;
        o.srdf = srdf;
        o.disableDefaultCollisions = true;
        const auto fast = std::make_shared<const UrdfRobot>(o);
        o.sphereModel = false;
        const auto fcl = std::make_shared<const UrdfRobot>(o);
        const auto fastScene = loadArmScene(fast, obstacles), fclScene = loadArmScene(fcl, obstacles);
        const Workload w = workload(*fclScene, fastScene->bounds());
        nlohmann::json out{
            {"robot", name},       {"scene", sceneName},    {"configurations", kConfigurations},
            {"motions", kMotions}, {"motion_rad", kMotion}, {"sphere_model", fast->isSphereModel()}};
        // Where the default speed field is not flat: the free configurations whose obstacle distance exceeds
        // d_min.
        const SpeedField speed(fastScene);
        std::size_t free = 0, aboveMin = 0, atMax = 0;
        for (const auto& q : w.configurations)
        {
            if (!fastScene->isValid(q))
                continue;
            const double d = fastScene->obstacleClearance(q, nullptr, speed.dMax());
            ++free;
            aboveMin += d > speed.dMin();
            atMax += d >= speed.dMax();
        }
        out["free_configurations"] = free;
        out["free_above_d_min"] = aboveMin;
        out["free_at_d_max"] = atMax;
        double sink = 0;
        for (const auto& [label, scene] : {std::pair{"fcl", fclScene}, std::pair{"spheres", fastScene}})
        {
            Eigen::VectorXd g;
            out[label]["valid_us"] =
                1e6 * perCall(kConfigurations, [&](int i) { sink += scene->isValid(w.configurations[i]); });
            out[label]["clearance_us"] =
                1e6 * perCall(kConfigurations, [&](int i) { sink += scene->clearance(w.configurations[i]); });
            out[label]["clearance_gradient_us"] =
                1e6 *
                perCall(kConfigurations, [&](int i) { sink += scene->clearance(w.configurations[i], &g); });
            // What the speed field asks: the distance to the obstacles alone, with its gradient, up to d_max.
            out[label]["obstacle_distance_us"] =
                1e6 * perCall(kConfigurations, [&](int i)
                              { sink += scene->obstacleClearance(w.configurations[i], &g, speed.dMax()); });
            out[label]["motion_us"] =
                1e6 * perCall(kMotions,
                              [&](int i)
                              {
                                  const auto& [a, b] = w.motions[i];
                                  sink += scene->segmentValidFraction(a, b, scene->segmentTolerance());
                              });
        }
        for (const char* cost :
             {"valid_us", "clearance_us", "clearance_gradient_us", "obstacle_distance_us", "motion_us"})
            out["speedup"][cost] = out["fcl"][cost].get<double>() / out["spheres"][cost].get<double>();
        out["simd"] = measureSimd(*fastScene, w, rowsPrefix, sink);
        out["checksum"] = sink;  // keeps the calls from being optimised away
        return out;
    }
}  // namespace

int main(int argc, char** argv)
{
    std::string prefix = "collision", rows;
    for (int i = 2; i + 1 < argc; i += 2)
        (std::string(argv[i]) == "--rows" ? rows : prefix) = argv[i + 1];
    if (argc < 2 || argc % 2 != 0)
    {
        std::fprintf(
            stderr,
            "usage: %s SHARED_DATA [--out PREFIX] [--rows DIR]\n"
            "  --rows DIR: also write the UR5's and Panda's configurations there (ur5.free.rows, ...)\n"
            "              for benchmarks/vamp/VampCollision.cc\n",
            argv[0]);
        return 2;
    }
    const std::string shared = argv[1];
    const std::string box = shared + "/vamp_mbm/ur5/problems_extracted/problems/box_ur5/scene0001.yaml";
    try
    {
        nlohmann::json results = nlohmann::json::array();
        results.push_back(measure("UR5 (VAMP spherized)", shared + "/vamp_mbm/ur5/ur5_spherized.urdf",
                                  OMPL_HNT_ROBOTS_DIR "/ur5_spherized.srdf", "box (UR5 problem 1)", box,
                                  rows.empty() ? "" : rows + "/ur5"));
        results.push_back(measure("Panda (VAMP spherized)", shared + "/vamp_mbm/panda/panda_spherized.urdf",
                                  shared + "/vamp_mbm/panda/panda.srdf", "box (UR5 problem 1)", box,
                                  rows.empty() ? "" : rows + "/panda"));
        results.push_back(measure(
            "Spot with its arm on a planar base (VAMP spherized)",
            shared + "/vamp_mbm/spotarm/spotarm_spherized.urdf", OMPL_HNT_ROBOTS_DIR "/spotarm_mobile.srdf",
            "TurtleBot3 house (boxes, 4 meshes)", shared + "/turtlebot3_house/turtlebot3_house/model.sdf"));
        const nlohmann::json doc{{"benchmark", "collision costs"}, {"robots", results}};
        writeStreamAtomically(prefix + ".json", [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
        std::ostringstream md;
        md << "# Collision costs: FCL against the sphere model, one core\n\n"
           << kConfigurations << " uniform configurations, " << kMotions << " certified motions of "
           << kMotion
           << " rad from within 5 cm of contact. Microseconds per call; the obstacle distance is the speed "
              "field's query (obstacles alone, with the gradient, up to d_max).\n\n"
           << "| robot | scene | path | valid? | clearance | with gradient | obstacle distance | 0.1 rad "
              "motion "
              "|\n|---|---|---|---:|---:|---:|---:|---:|\n";
        char line[256];
        for (const auto& r : results)
        {
            for (const char* path : {"fcl", "spheres"})
            {
                std::snprintf(line, sizeof line, "| %s | %s | %s | %.2f | %.2f | %.2f | %.2f | %.1f |\n",
                              r["robot"].get<std::string>().c_str(), r["scene"].get<std::string>().c_str(),
                              path, r[path]["valid_us"].get<double>(), r[path]["clearance_us"].get<double>(),
                              r[path]["clearance_gradient_us"].get<double>(),
                              r[path]["obstacle_distance_us"].get<double>(),
                              r[path]["motion_us"].get<double>());
                md << line;
            }
            std::snprintf(
                line, sizeof line, "| %s | %s | speed-up | %.1f x | %.1f x | %.1f x | %.1f x | %.1f x |\n",
                r["robot"].get<std::string>().c_str(), r["scene"].get<std::string>().c_str(),
                r["speedup"]["valid_us"].get<double>(), r["speedup"]["clearance_us"].get<double>(),
                r["speedup"]["clearance_gradient_us"].get<double>(),
                r["speedup"]["obstacle_distance_us"].get<double>(), r["speedup"]["motion_us"].get<double>());
            md << line;
        }
        md << "\nThe batched calls, the SIMD core where it applies (Spot's house has meshes: there the same "
              "calls "
              "take the scalar path): one configuration alone [us]; "
              "nanoseconds per free configuration (no early exit) in batches of 8, 16 and 64; the certified "
              "0.1 rad motion as one batched check [us] (the sphere model's row above traces it "
              "sequentially); "
              "the same motions at 32 states per radian, discrete [us].\n\n"
           << "| robot | one | batch 8 | batch 16 | batch 64 | certified motion | discrete/32 motion |\n"
              "|---|---:|---:|---:|---:|---:|---:|\n";
        for (const auto& r : results)
        {
            const auto& simd = r["simd"];
            std::snprintf(line, sizeof line, "| %s | %.2f | %.0f | %.0f | %.0f | %.2f | %.2f |\n",
                          r["robot"].get<std::string>().c_str(), simd["valid_one_us"].get<double>(),
                          simd["batches"][0]["free_ns_per_configuration"].get<double>(),
                          simd["batches"][1]["free_ns_per_configuration"].get<double>(),
                          simd["batches"][2]["free_ns_per_configuration"].get<double>(),
                          simd["motion_us"].get<double>(), simd["discrete_32_motion_us"].get<double>());
            md << line;
        }
        md << "\nThe default speed field (d_min = 0.005, d_max = 0.05 of the space's longest side): free "
              "configurations whose obstacle distance is above d_min, and at d_max:\n\n";
        for (const auto& r : results)
            md << "- " << r["robot"].get<std::string>() << ": " << r["free_above_d_min"].get<std::size_t>()
               << " and " << r["free_at_d_max"].get<std::size_t>() << " of "
               << r["free_configurations"].get<std::size_t>() << "\n";
        md << "\nCommand: `build/benchmarks/ompl_hnt_collision_costs ../shared/data --out "
              "benchmarks/results/collision/collision`\n";
        writeStreamAtomically(prefix + ".md", [&](std::ostream& out) { out << md.str(); });
        std::printf("%s", md.str().c_str());
    }
    catch (const Error& e)
    {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
    return 0;
}
