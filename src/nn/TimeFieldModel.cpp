#include "ompl_hnt/nn/TimeFieldModel.h"

#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/BinaryFile.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr char kMagic[9] = "HNTMODL1";
        // 2 adds the prior section (before the weights), 3 the scene's fingerprint, 4 the roadmap's.
        constexpr std::uint32_t kVersion = 4;

        void putArchitecture(BinaryWriter& w, const nn::Architecture& a)
        {
            w.put<std::uint32_t>(static_cast<std::uint32_t>(a.output));
            w.put<std::uint32_t>(a.dimension);
            w.put<std::uint32_t>(a.frequencies);
            w.put<std::uint32_t>(a.blocks);
            w.put<std::uint32_t>(a.headWidth);
            w.put(a.fourierSigma);
            w.put(a.epsilon);
            w.put(a.seed);
        }

        nn::Architecture getArchitecture(BinaryReader& r)
        {
            nn::Architecture a;
            a.output = static_cast<nn::OutputForm>(r.get<std::uint32_t>());
            a.dimension = r.get<std::uint32_t>();
            a.frequencies = r.get<std::uint32_t>();
            a.blocks = r.get<std::uint32_t>();
            a.headWidth = r.get<std::uint32_t>();
            a.fourierSigma = r.get<double>();
            a.epsilon = r.get<double>();
            a.seed = r.get<std::uint64_t>();
            try
            {
                a.check();
            }
            catch (const ArgumentError& e)
            {
                r.fail(std::string("bad architecture: ") + e.what());
            }
            return a;
        }

        void putWeights(BinaryWriter& w, const nn::Matrix<float>& fourier,
                        const nn::Vector<float>& parameters)
        {
            w.putArray(fourier.data(), static_cast<std::size_t>(fourier.size()));
            w.putArray(parameters.data(), static_cast<std::size_t>(parameters.size()));
        }

        /** \brief The Fourier matrix and weights of a network of architecture \e a, checked. */
        nn::TimeNetwork<float> getNetwork(BinaryReader& r, const nn::Architecture& a,
                                          std::shared_ptr<const nn::TimeNetwork<float>> prior)
        {
            const auto fourier = r.getArray<float>();
            const auto params = r.getArray<float>();
            if (fourier.size() != static_cast<std::size_t>(a.frequencies) * a.dimension)
                r.fail("Fourier matrix has the wrong size");
            if (params.size() != a.parameterCount())
                r.fail(std::to_string(params.size()) + " weights, the architecture has " +
                       std::to_string(a.parameterCount()));
            const nn::Matrix<float> f =
                Eigen::Map<const nn::Matrix<float>>(fourier.data(), a.frequencies, a.dimension);
            const nn::Vector<float> p =
                Eigen::Map<const nn::Vector<float>>(params.data(), static_cast<Eigen::Index>(params.size()));
            if (!p.allFinite() || !f.allFinite())
                r.fail("non-finite weights");
            try
            {
                return nn::TimeNetwork<float>(a, p, f, std::move(prior));
            }
            catch (const ArgumentError& e)
            {
                r.fail(std::string("weights do not fit the architecture: ") + e.what());
            }
        }
    }  // namespace

    TimeFieldModel TimeFieldModel::fromNetwork(const nn::TimeNetwork<float>& net, const Bounds& bounds,
                                               double dMin, double dMax)
    {
        TimeFieldModel m;
        m.architecture = net.architecture();
        m.parameters = net.parameters();
        m.fourier = net.fourier();
        m.prior = net.prior();
        m.bounds = bounds;
        m.dMin = dMin;
        m.dMax = dMax;
        return m;
    }

    nn::TimeNetwork<float> TimeFieldModel::network() const
    {
        return nn::TimeNetwork<float>(architecture, parameters, fourier, prior);
    }

    bool TimeFieldModel::fitsScene(const Scene& scene) const
    {
        return sceneFingerprint == 0 || sceneFingerprint == scene.fingerprint();
    }

    std::string TimeFieldModel::roadmapPathFor(const std::string& modelPath)
    {
        const std::string ext = ".hnt";
        const bool hnt = modelPath.size() >= ext.size() &&
                         modelPath.compare(modelPath.size() - ext.size(), ext.size(), ext) == 0;
        return hnt ? modelPath + "r" : modelPath + ".hntr";
    }

    void TimeFieldModel::save(const std::string& path) const
    {
        BinaryWriter w;
        putArchitecture(w, architecture);
        w.putArray(bounds.lo().data(), bounds.dimension());
        w.putArray(bounds.hi().data(), bounds.dimension());
        w.put(dMin);
        w.put(dMax);
        w.putString(scene);
        w.putString(mode);
        w.put(pairs);
        w.put(epochs);
        w.put(trainSeconds);
        w.put(sceneFingerprint);
        w.put(roadmapFingerprint);
        // The prior comes first: the network is built on it.
        w.put<std::uint32_t>(prior ? 1 : 0);
        if (prior)
        {
            putArchitecture(w, prior->architecture());
            putWeights(w, prior->fourier(), prior->parameters());
        }
        putWeights(w, fourier, parameters);
        w.save(path, kMagic, kVersion);
    }

    TimeFieldModel TimeFieldModel::load(const std::string& path)
    {
        BinaryReader r(path, kMagic, kVersion, "model", 1);
        TimeFieldModel m;
        m.architecture = getArchitecture(r);
        const auto& a = m.architecture;
        auto lo = r.getArray<double>(64), hi = r.getArray<double>(64);
        if (lo.size() != a.dimension || hi.size() != a.dimension)
            r.fail("bounds of dimension " + std::to_string(lo.size()) + " for a " +
                   std::to_string(a.dimension) + "D network");
        try
        {
            m.bounds = Bounds(Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size())),
                              Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size())));
        }
        catch (const ArgumentError& e)
        {
            r.fail(e.what());
        }
        m.dMin = r.get<double>();
        m.dMax = r.get<double>();
        if (!(m.dMin > 0) || !(m.dMax > m.dMin))
            r.fail("bad speed parameters");
        m.scene = r.getString();
        m.mode = r.getString();
        m.pairs = r.get<std::uint64_t>();
        m.epochs = r.get<std::uint64_t>();
        m.trainSeconds = r.get<double>();
        if (r.version() >= 3)
            m.sceneFingerprint = r.get<std::uint64_t>();
        if (r.version() >= 4)
            m.roadmapFingerprint = r.get<std::uint64_t>();
        if (r.version() >= 2 && r.get<std::uint32_t>() != 0)
            m.prior =
                std::make_shared<const nn::TimeNetwork<float>>(getNetwork(r, getArchitecture(r), nullptr));
        const nn::TimeNetwork<float> net = getNetwork(r, a, m.prior);
        r.expectEnd();
        m.fourier = net.fourier();
        m.parameters = net.parameters();
        return m;
    }
}  // namespace ompl_hnt
