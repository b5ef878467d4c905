#pragma once

#include <Eigen/Core>
#include <memory>

#include "ompl_hnt/nn/TimeFieldModel.h"

namespace ompl_hnt
{
    /** \brief A trained travel-time field as a const, thread-safe query object in world coordinates:
        T(a, b) and its gradients in both ends, single or batched (batches split over OpenMP threads). */
    class TimeField
    {
      public:
        explicit TimeField(TimeFieldModel model);

        /** \brief Throws FileError (see TimeFieldModel::load). */
        static std::shared_ptr<const TimeField> load(const std::string& path);

        const TimeFieldModel& model() const { return model_; }
        std::size_t dimension() const { return model_.architecture.dimension; }

        /** \brief Throws ArgumentError on a wrong dimension or non-finite input. */
        double time(const Eigen::Ref<const Eigen::VectorXd>& a,
                    const Eigen::Ref<const Eigen::VectorXd>& b) const;
        double timeAndGradients(const Eigen::Ref<const Eigen::VectorXd>& a,
                                const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd* gradA,
                                Eigen::VectorXd* gradB) const;

        /** \brief Column i of A with column i of B (d x N each). */
        Eigen::VectorXd times(const Eigen::Ref<const Eigen::MatrixXd>& A,
                              const Eigen::Ref<const Eigen::MatrixXd>& B) const;
        void timesAndGradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                               const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::VectorXd& T,
                               Eigen::MatrixXd* gradA, Eigen::MatrixXd* gradB) const;

      private:
        void check(const Eigen::Ref<const Eigen::MatrixXd>& A,
                   const Eigen::Ref<const Eigen::MatrixXd>& B) const;

        TimeFieldModel model_;
        nn::TimeNetwork<float> net_;
    };
}  // namespace ompl_hnt
