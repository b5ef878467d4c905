// Model files (.hnt): header, architecture and weights, then the field answering one query.
#include "FuzzInput.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/nn/TimeFieldModel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_hnt::fuzz::parseFile(data, size, ".hnt",
                                     [](const std::string& path)
                                     {
                                         ompl_hnt::TimeField field(ompl_hnt::TimeFieldModel::load(path));
                                         const Eigen::VectorXd q = field.model().bounds.center();
                                         field.time(q, q);
                                     });
}
