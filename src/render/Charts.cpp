#include "ompl_hnt/render/Charts.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Statistics.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr double kWidth = 1000, kHeight = 600, kLeft = 90, kRight = 20, kTop = 70, kBottom = 170;
        const Colour kInk{0.15, 0.15, 0.15}, kGrid{0.85, 0.85, 0.85};

        // A white canvas in pixel coordinates (y down) with the title.
        std::unique_ptr<Picture> canvas(const std::string& title)
        {
            auto p = std::make_unique<Picture>(Eigen::Vector2d(0, 0), Eigen::Vector2d(kWidth, kHeight),
                                               static_cast<int>(kWidth));
            p->paint([](const Eigen::Vector2d&) { return Colour{1, 1, 1}; });
            p->text({kLeft, 28}, title, kInk, 18);
            return p;
        }

        double plotY(double fraction)
        {
            return kHeight - kBottom - fraction * (kHeight - kTop - kBottom);
        }

        // Horizontal grid lines and their labels at the given fractions of the plot height.
        void axis(Picture& p, const std::vector<std::pair<double, std::string>>& ticks,
                  const std::string& name)
        {
            for (const auto& [f, text] : ticks)
            {
                p.polyline({{kLeft, plotY(f)}, {kWidth - kRight, plotY(f)}}, kGrid, 1);
                p.text({kLeft - 8 - 6.5 * static_cast<double>(text.size()), plotY(f) + 4}, text, kInk, 12);
            }
            p.text({18, plotY(0.5) + 40}, name, kInk, 13, true);
        }

        // A group's name under the plot, turned so long names fit.
        void groupLabel(Picture& p, double x, const std::string& name)
        {
            p.text({x + 4, kHeight - kBottom + 10 + 6.6 * static_cast<double>(name.size())}, name, kInk, 12,
                   true);
        }

        std::string format(double v)
        {
            std::ostringstream s;
            s << v;
            return s.str();
        }

    }  // namespace

    Colour categoricalColour(std::size_t i)
    {
        static const Colour palette[10] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                                           {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                           {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                                           {0.09, 0.75, 0.81}};
        return palette[i % 10];
    }

    void saveBarChart(const std::string& path, const std::string& title,
                      const std::vector<std::string>& groups, const std::vector<std::string>& series,
                      const std::vector<std::vector<double>>& values, const std::string& axisName,
                      double maxValue)
    {
        if (values.size() != groups.size() || groups.empty() || series.empty() || !(maxValue > 0))
            throw ArgumentError("bar chart: one row of values per group, some series and a positive maximum");
        for (const auto& row : values)
            if (row.size() != series.size())
                throw ArgumentError("bar chart: a row has " + std::to_string(row.size()) + " values for " +
                                    std::to_string(series.size()) + " series");
        auto p = canvas(title);
        std::vector<std::pair<double, std::string>> ticks;
        for (int k = 0; k <= 4; ++k)
            ticks.emplace_back(k / 4.0, format(maxValue * k / 4.0));
        axis(*p, ticks, axisName);
        const double groupWidth = (kWidth - kLeft - kRight) / static_cast<double>(groups.size());
        const double bar = 0.8 * groupWidth / static_cast<double>(series.size());
        for (std::size_t g = 0; g < groups.size(); ++g)
        {
            const double x0 = kLeft + g * groupWidth + 0.1 * groupWidth;
            for (std::size_t s = 0; s < series.size(); ++s)
                if (std::isfinite(values[g][s]))
                    p->rectangle({x0 + s * bar, plotY(0)},
                                 {x0 + (s + 0.9) * bar, plotY(std::clamp(values[g][s] / maxValue, 0.0, 1.0))},
                                 categoricalColour(s));
            groupLabel(*p, x0 + 0.4 * groupWidth - 10, groups[g]);
        }
        for (std::size_t s = 0; s < series.size(); ++s)
        {
            const double x = kLeft + (kWidth - kLeft) * static_cast<double>(s % 5) / 5.0,
                         y = 46 + 16 * (s / 5);
            p->rectangle({x, y - 10}, {x + 12, y}, categoricalColour(s));
            p->text({x + 16, y}, series[s], kInk, 12);
        }
        p->save(path);
    }

    void saveBoxPlot(const std::string& path, const std::string& title, const std::vector<std::string>& names,
                     const std::vector<std::vector<double>>& samples, const std::string& axisName)
    {
        if (names.size() != samples.size() || names.empty())
            throw ArgumentError("box plot: one sample list per name");
        std::vector<std::vector<double>> logs(samples.size());
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t i = 0; i < samples.size(); ++i)
            for (const double v : samples[i])
                if (v > 0 && std::isfinite(v))
                {
                    logs[i].push_back(std::log10(v));
                    lo = std::min(lo, logs[i].back());
                    hi = std::max(hi, logs[i].back());
                }
        if (!(lo <= hi))
            throw ArgumentError("box plot: no positive sample");
        lo = std::floor(lo), hi = std::max(std::ceil(hi), lo + 1);
        auto frac = [&](double v) { return (v - lo) / (hi - lo); };
        auto p = canvas(title);
        std::vector<std::pair<double, std::string>> ticks;
        for (double e = lo; e <= hi; ++e)
            ticks.emplace_back(frac(e), format(std::pow(10.0, e)));
        axis(*p, ticks, axisName);
        const double slot = (kWidth - kLeft - kRight) / static_cast<double>(names.size());
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            const double x = kLeft + (i + 0.5) * slot, w = 0.3 * slot;
            groupLabel(*p, x - 8, names[i]);
            if (logs[i].empty())
                continue;
            const Colour c = categoricalColour(i);
            const double q05 = quantile(logs[i], 0.05), q25 = quantile(logs[i], 0.25),
                         q50 = quantile(logs[i], 0.5), q75 = quantile(logs[i], 0.75),
                         q95 = quantile(logs[i], 0.95);
            p->polyline({{x, plotY(frac(q05))}, {x, plotY(frac(q95))}}, kInk, 1.5);
            p->rectangle({x - w, plotY(frac(q25))}, {x + w, plotY(frac(q75))}, c);
            p->polyline({{x - w, plotY(frac(q50))}, {x + w, plotY(frac(q50))}}, kInk, 2.5);
        }
        p->save(path);
    }
}  // namespace ompl_hnt
