#include "ompl_hnt/roadmap/PairDataset.h"

#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/BinaryFile.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr char kMagic[9] = "HNTPAIR1";
        constexpr std::uint32_t kVersion = 1;

        template <typename M>
        void putMatrix(BinaryWriter& w, const M& m)
        {
            w.putArray(m.data(), static_cast<std::size_t>(m.size()));
        }

        template <typename M>
        void getMatrix(BinaryReader& r, M& m)
        {
            const auto values = r.getArray<float>();
            if (values.size() != static_cast<std::size_t>(m.size()))
                r.fail("array of " + std::to_string(values.size()) + " values where " +
                       std::to_string(m.size()) + " belong");
            std::copy(values.begin(), values.end(), m.data());
        }
    }  // namespace

    void PairDataset::resize(std::size_t d, std::size_t n)
    {
        const auto rows = static_cast<Eigen::Index>(d), cols = static_cast<Eigen::Index>(n);
        start.resize(rows, cols);
        goal.resize(rows, cols);
        gradientStart.resize(rows, cols);
        gradientGoal.resize(rows, cols);
        speedStart.resize(cols);
        speedGoal.resize(cols);
        upper.resize(cols);
        lower.resize(cols);
    }

    void PairDataset::check() const
    {
        const auto n = start.cols();
        const bool sizes = goal.cols() == n && gradientStart.cols() == n && gradientGoal.cols() == n &&
                           speedStart.size() == n && speedGoal.size() == n && upper.size() == n &&
                           lower.size() == n && goal.rows() == start.rows() &&
                           gradientStart.rows() == start.rows() && gradientGoal.rows() == start.rows();
        if (!sizes)
            throw ArgumentError("pair dataset: arrays disagree in size");
        if (!start.allFinite() || !goal.allFinite() || !gradientStart.allFinite() ||
            !gradientGoal.allFinite() || !speedStart.allFinite() || !speedGoal.allFinite() ||
            !lower.allFinite())
            throw ArgumentError("pair dataset: non-finite values");
        for (Eigen::Index i = 0; i < n; ++i)
            if (std::isnan(upper[i]) || !(lower[i] <= upper[i]) || speedStart[i] <= 0 || speedGoal[i] <= 0)
                throw ArgumentError("pair dataset: pair " + std::to_string(i) + " has bad bounds or speeds");
    }

    void PairDataset::save(const std::string& path) const
    {
        check();
        BinaryWriter w;
        w.put<std::uint64_t>(dimension());
        w.put<std::uint64_t>(size());
        for (const Eigen::MatrixXf* m : {&start, &goal, &gradientStart, &gradientGoal})
            putMatrix(w, *m);
        for (const Eigen::VectorXf* v : {&speedStart, &speedGoal, &upper, &lower})
            putMatrix(w, *v);
        w.save(path, kMagic, kVersion);
    }

    PairDataset PairDataset::load(const std::string& path)
    {
        BinaryReader r(path, kMagic, kVersion, "pair dataset");
        const auto d = r.get<std::uint64_t>(), n = r.get<std::uint64_t>();
        if (d < 1 || d > 64 || n > (std::uint64_t{1} << 32))
            r.fail("implausible dimension or size");
        PairDataset data;
        data.resize(d, n);
        for (Eigen::MatrixXf* m : {&data.start, &data.goal, &data.gradientStart, &data.gradientGoal})
            getMatrix(r, *m);
        for (Eigen::VectorXf* v : {&data.speedStart, &data.speedGoal, &data.upper, &data.lower})
            getMatrix(r, *v);
        r.expectEnd();
        try
        {
            data.check();
        }
        catch (const ArgumentError& e)
        {
            r.fail(e.what());
        }
        return data;
    }
}  // namespace ompl_hnt
