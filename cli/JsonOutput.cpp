#include "JsonOutput.h"

namespace ompl_hnt::cli
{
    std::string jsonText(const nlohmann::json& j)
    {
        return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    }

    nlohmann::json toJson(const Eigen::VectorXd& q)
    {
        return std::vector<double>(q.data(), q.data() + q.size());
    }

    nlohmann::json boundsJson(const Scene& scene)
    {
        nlohmann::json bounds = nlohmann::json::array();
        for (std::size_t i = 0; i < scene.dimension(); ++i)
        {
            const auto k = static_cast<Eigen::Index>(i);
            bounds.push_back({scene.bounds().lo()[k], scene.bounds().hi()[k]});
        }
        return bounds;
    }

    nlohmann::json trainingJson(const TrainedField& trained, const std::string& modelPath)
    {
        const TrainingReport& r = trained.report;
        nlohmann::json validation = nlohmann::json::array();
        for (const auto& v : trained.validation)
            validation.push_back({{"epoch", v.epoch},
                                  {"median_rel_error", v.medianRelativeError},
                                  {"direction_agreement", v.directionAgreement}});
        return {{"mode", trained.model.mode},
                {"pairs", trained.pairs},
                {"epochs", r.epochs},
                {"steps", r.steps},
                {"train_time_s", r.seconds},
                {"step_ms", r.stepMilliseconds},
                {"final_loss", r.finalLoss},
                {"final_terms",
                 {{"eikonal", r.lastTerms.eikonal},
                  {"td", r.lastTerms.td},
                  {"normal", r.lastTerms.normal},
                  {"roadmap", r.lastTerms.roadmap}}},
                {"stop_reason", r.stopReason},
                {"rollbacks", r.rollbacks},
                {"roadmap_nodes", trained.roadmap->size()},
                {"roadmap_components", trained.roadmap->componentCount()},
                {"roadmap_components_may_join", trained.roadmap->componentsMayJoin()},
                {"roadmap_joins", trained.roadmap->stats().joins},
                {"roadmap_join_searches", trained.roadmap->stats().joinSearches},
                {"motion_check", trained.roadmap->field().scene().motionCheck().name()},
                {"roadmap_time_s", trained.roadmap->stats().seconds},
                {"pairs_time_s", trained.pairSeconds},
                {"free_ends_inside_spheres", trained.freeEnds.insideSpheres},
                {"roadmap_sample_budget_reached", trained.roadmap->stats().sampleBudgetReached},
                {"prior_epochs", trained.priorReport.epochs},
                {"prior_train_time_s", trained.priorReport.seconds},
                {"parameters", trained.model.parameters.size()},
                {"validation", validation},
                {"out", modelPath},
                {"roadmap", TimeFieldModel::roadmapPathFor(modelPath)}};
    }
}  // namespace ompl_hnt::cli
