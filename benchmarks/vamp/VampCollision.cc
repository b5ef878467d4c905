// The peer's side of the collision microbenchmark (benchmarks/vamp_peer.sh): VAMP's own collision check of a
// rake of configurations (Robot::fkcc, its SIMD forward kinematics and sphere tests) timed on the very
// configurations ompl_hnt_collision_costs wrote, in the scene VAMP's driver builds from the MoveIt YAML.
// Compiled against ../shared/peers/vamp (its driver included for its scene loader), never part of the library.
// Usage: vamp_collision ROBOT SCENE.yaml FAMILY ROWS_FILE [--only-free]
//        (ROWS_FILE: "N D" then N rows of D joint values; JSON on stdout)
#define main vamp_mbm_main
#include "vamp_mbm.cc"
#undef main

#include <chrono>
#include <fstream>

namespace
{
    std::vector<std::array<float, 16>> readRows(const std::string& path, std::size_t dimension)
    {
        std::ifstream in(path);
        std::size_t n = 0, d = 0;
        if (!(in >> n >> d) || d != dimension)
            throw std::runtime_error(path + ": expected 'N " + std::to_string(dimension) + "' first");
        std::vector<std::array<float, 16>> rows(n);
        for (auto& row : rows)
            for (std::size_t j = 0; j < d; ++j)
                if (!(in >> row[j]))
                    throw std::runtime_error(path + ": too few values");
        return rows;
    }

    /** VAMP's block of \e rake rows from \e first (joint by joint, a lane per row). */
    template <typename Robot>
    auto blockOf(const std::vector<std::array<float, 16>>& rows, std::size_t first)
    {
        typename Robot::template ConfigurationBlock<rake> block;
        for (std::size_t j = 0; j < Robot::dimension; ++j)
        {
            std::array<float, rake> lanes;
            for (std::size_t k = 0; k < rake; ++k)
                lanes[k] = rows[first + k][j];
            block[j] = vamp::FloatVector<rake>(lanes);
        }
        return block;
    }

    template <typename Robot>
    int measure(const std::string& scene, const std::string& family, const std::string& rowsFile, bool onlyFree)
    {
        SceneStats stats;
        const EnvironmentVector ev(load_scene(scene, family, stats));
        const auto given = readRows(rowsFile, Robot::dimension);
        // Per row: VAMP's answer alone (its rake filled with copies of the row).
        std::string answers;
        for (const auto& row : given)
        {
            const std::vector<std::array<float, 16>> same(rake, row);
            answers += Robot::template fkcc<rake>(ev, blockOf<Robot>(same, 0)) ? '1' : '0';
        }
        // Timed: the rows VAMP calls free too, so that every check is a whole one (no early exit), as the
        // other side's free rows are.
        std::vector<std::array<float, 16>> rows;
        for (std::size_t i = 0; i < given.size(); ++i)
            if (answers[i] == '1' || !onlyFree)
                rows.push_back(given[i]);
        std::size_t blocked = 0, repeats = 0;
        const auto start = std::chrono::steady_clock::now();
        double seconds = 0;
        while (seconds < 0.5)  // whole passes until half a second has gone
        {
            for (std::size_t i = 0; i + rake <= rows.size(); i += rake)
                blocked += !Robot::template fkcc<rake>(ev, blockOf<Robot>(rows, i));
            ++repeats;
            seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        const std::size_t checked = rows.size() / rake * rake * repeats;
        std::cout << "{\"rake\": " << rake << ", \"rows\": " << given.size() << ", \"timed_rows\": " << rows.size()
                  << ", \"ns_per_configuration\": "
                  << 1e9 * seconds / static_cast<double>(checked)
                  << ", \"blocked_rakes\": " << blocked / repeats << ", \"free\": \"" << answers << "\"}\n";
        return 0;
    }
}  // namespace

int main(int argc, char** argv)
{
    if (argc != 5 && !(argc == 6 && std::string(argv[5]) == "--only-free"))
    {
        std::cerr << "usage: vamp_collision ROBOT SCENE.yaml FAMILY ROWS_FILE [--only-free]\n"
                     "  --only-free: time only the rows VAMP calls free (whole checks, no early exit)\n";
        return 2;
    }
    const bool onlyFree = argc == 6;
    try
    {
        const std::string robot = argv[1];
        if (robot == "ur5")
            return measure<vamp::robots::UR5>(argv[2], argv[3], argv[4], onlyFree);
        if (robot == "panda")
            return measure<vamp::robots::Panda>(argv[2], argv[3], argv[4], onlyFree);
        std::cerr << "unknown robot " << robot << "\n";
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
}
