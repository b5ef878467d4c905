#include "ompl_hnt/nn/TimeField.h"

#include <omp.h>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    TimeField::TimeField(TimeFieldModel model) : model_(std::move(model)), net_(model_.network()) {}

    std::shared_ptr<const TimeField> TimeField::load(const std::string& path)
    {
        return std::make_shared<const TimeField>(TimeFieldModel::load(path));
    }

    void TimeField::check(const Eigen::Ref<const Eigen::MatrixXd>& A,
                          const Eigen::Ref<const Eigen::MatrixXd>& B) const
    {
        if (static_cast<std::size_t>(A.rows()) != dimension() ||
            static_cast<std::size_t>(B.rows()) != dimension() || A.cols() != B.cols())
            throw ArgumentError("time field: queries must have " + std::to_string(dimension()) +
                                " coordinates and come in pairs");
        if (!A.allFinite() || !B.allFinite())
            throw ArgumentError("time field: query is not finite");
    }

    void TimeField::timesAndGradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                      const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::VectorXd& T,
                                      Eigen::MatrixXd* gradA, Eigen::MatrixXd* gradB) const
    {
        check(A, B);
        const Eigen::Index n = A.cols(), d = A.rows();
        T.resize(n);
        const bool grads = gradA || gradB;
        if (gradA)
            gradA->resize(d, n);
        if (gradB)
            gradB->resize(d, n);
        const Eigen::VectorXd centre = model_.centre();
        const double scale = model_.scale();
        constexpr Eigen::Index kChunk = 256;
        const Eigen::Index chunks = (n + kChunk - 1) / kChunk;
#pragma omp parallel if (chunks > 1)
        {
            // Threads split the batch; Eigen's own GEMM threading inside would only add overhead (a small
            // batch of MPC rollouts otherwise pays for a thread team on every product).
            omp_set_num_threads(1);
            // Scratch kept per thread across calls: MPC asks for many small batches, and fresh buffers each
            // time cost more in page faults than the network itself.
            thread_local nn::TimeNetwork<float>::Workspace w;
            thread_local nn::Vector<float> t;
            thread_local nn::Matrix<float> ga, gb;
#pragma omp for schedule(dynamic, 1)
            for (Eigen::Index c = 0; c < chunks; ++c)
            {
                const Eigen::Index first = c * kChunk, count = std::min(kChunk, n - first);
                const nn::Matrix<float> xa =
                    ((A.middleCols(first, count).colwise() - centre) / scale).cast<float>();
                const nn::Matrix<float> xb =
                    ((B.middleCols(first, count).colwise() - centre) / scale).cast<float>();
                net_.forward(xa, xb, w, t, grads ? &ga : nullptr, grads ? &gb : nullptr);
                T.segment(first, count) = t.cast<double>() * scale;
                if (gradA)
                    gradA->middleCols(first, count) = ga.cast<double>();
                if (gradB)
                    gradB->middleCols(first, count) = gb.cast<double>();
            }
        }
    }

    Eigen::VectorXd TimeField::times(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                     const Eigen::Ref<const Eigen::MatrixXd>& B) const
    {
        Eigen::VectorXd T;
        timesAndGradients(A, B, T, nullptr, nullptr);
        return T;
    }

    double TimeField::timeAndGradients(const Eigen::Ref<const Eigen::VectorXd>& a,
                                       const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd* gradA,
                                       Eigen::VectorXd* gradB) const
    {
        Eigen::VectorXd T;
        Eigen::MatrixXd ga, gb;
        timesAndGradients(a, b, T, gradA ? &ga : nullptr, gradB ? &gb : nullptr);
        if (gradA)
            *gradA = ga.col(0);
        if (gradB)
            *gradB = gb.col(0);
        return T[0];
    }

    double TimeField::time(const Eigen::Ref<const Eigen::VectorXd>& a,
                           const Eigen::Ref<const Eigen::VectorXd>& b) const
    {
        return timeAndGradients(a, b, nullptr, nullptr);
    }
}  // namespace ompl_hnt
