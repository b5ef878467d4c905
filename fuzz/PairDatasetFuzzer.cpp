// Pair-dataset files: training pairs with their travel-time bounds.
#include "FuzzInput.h"
#include "ompl_hnt/roadmap/PairDataset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_hnt::fuzz::parseFile(data, size, ".pairs",
                                     [](const std::string& path) { ompl_hnt::PairDataset::load(path); });
}
