// Generator strings: the input is what follows "gen:" (a generator name and its parameters).
#include "FuzzInput.h"
#include "ompl_hnt/scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    try
    {
        ompl_hnt::loadScene("gen:" + std::string(reinterpret_cast<const char*>(data), size));
    }
    catch (const ompl_hnt::Error&)
    {
    }
    return 0;
}
