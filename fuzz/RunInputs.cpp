// Runs a fuzz target over files (or every file under folders) once each, for builds without libFuzzer:
// ctest replays the seeds and the kept crash inputs with it. Exits 1 when an input escapes the contract
// (an exception other than ompl_hnt::Error aborts the program).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace
{
    void run(const std::filesystem::path& file)
    {
        std::ifstream in(file, std::ios::binary);
        const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
}  // namespace

int main(int argc, char** argv)
{
    std::size_t inputs = 0;
    for (int i = 1; i < argc; ++i)
    {
        const std::filesystem::path arg = argv[i];
        if (std::filesystem::is_directory(arg))
        {
            for (const auto& entry : std::filesystem::recursive_directory_iterator(arg))
                if (entry.is_regular_file())
                {
                    run(entry.path());
                    ++inputs;
                }
        }
        else if (std::filesystem::is_regular_file(arg))
        {
            run(arg);
            ++inputs;
        }
    }
    std::cout << "ran " << inputs << " inputs\n";
    return inputs > 0 ? 0 : 1;
}
