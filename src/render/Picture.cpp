#include "ompl_hnt/render/Picture.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/AtomicFile.h"

namespace ompl_hnt
{
    Colour viridis(double t)
    {
        static const std::array<Colour, 6> stops{{{0.267, 0.005, 0.329},
                                                  {0.254, 0.265, 0.530},
                                                  {0.164, 0.471, 0.558},
                                                  {0.134, 0.658, 0.517},
                                                  {0.478, 0.821, 0.318},
                                                  {0.993, 0.906, 0.144}}};
        t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (stops.size() - 1);
        const auto i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
        const double f = t - static_cast<double>(i);
        Colour c;
        for (int k = 0; k < 3; ++k)
            c[k] = (1 - f) * stops[i][k] + f * stops[i + 1][k];
        return c;
    }

    struct Picture::Cairo
    {
        cairo_surface_t* surface = nullptr;
        cairo_t* context = nullptr;
    };

    Picture::Picture(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int maxPixels)
        : lo_(lo), cairo_(std::make_unique<Cairo>())
    {
        const Eigen::Vector2d extent = hi - lo;
        if (!(extent.minCoeff() > 0) || maxPixels < 16 || maxPixels > 8192)
            throw ArgumentError("picture: empty window or a size outside [16, 8192] pixels");
        scale_ = maxPixels / extent.maxCoeff();
        width_ = std::max(1, static_cast<int>(std::lround(extent.x() * scale_)));
        height_ = std::max(1, static_cast<int>(std::lround(extent.y() * scale_)));
        cairo_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_);
        cairo_->context = cairo_create(cairo_->surface);
    }

    Picture::~Picture()
    {
        cairo_destroy(cairo_->context);
        cairo_surface_destroy(cairo_->surface);
    }

    Eigen::Vector2d Picture::toPixel(const Eigen::Vector2d& p) const
    {
        return (p - lo_) * scale_;
    }

    void Picture::paint(const std::function<Colour(const Eigen::Vector2d&)>& colourAt)
    {
        cairo_surface_flush(cairo_->surface);
        unsigned char* data = cairo_image_surface_get_data(cairo_->surface);
        const int stride = cairo_image_surface_get_stride(cairo_->surface);
#pragma omp parallel for schedule(dynamic, 8)
        for (int y = 0; y < height_; ++y)
        {
            auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
            for (int x = 0; x < width_; ++x)
            {
                const Colour c = colourAt(lo_ + Eigen::Vector2d(x + 0.5, y + 0.5) / scale_);
                auto byte = [](double v)
                { return static_cast<std::uint32_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); };
                row[x] = (byte(c[0]) << 16) | (byte(c[1]) << 8) | byte(c[2]);
            }
        }
        cairo_surface_mark_dirty(cairo_->surface);
    }

    void Picture::contours(const std::function<double(const Eigen::Vector2d&)>& value, int levels,
                           const Colour& colour, int step)
    {
        const int nx = width_ / step + 1, ny = height_ / step + 1;
        std::vector<double> v(static_cast<std::size_t>(nx) * ny);
#pragma omp parallel for schedule(dynamic, 4)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                v[static_cast<std::size_t>(j) * nx + i] =
                    value(lo_ + Eigen::Vector2d(i * step, j * step) / scale_);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (double x : v)
            if (std::isfinite(x))
            {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
        if (!(hi > lo) || levels < 1)
            return;
        cairo_t* cr = cairo_->context;
        cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
        cairo_set_line_width(cr, 1.0);
        auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j) * nx + i]; };
        for (int k = 1; k <= levels; ++k)
        {
            const double level = lo + (hi - lo) * k / (levels + 1);
            for (int j = 0; j + 1 < ny; ++j)
                for (int i = 0; i + 1 < nx; ++i)
                {
                    // Corners counter-clockwise; each edge crossed by the level gives one end point.
                    const std::array<std::array<int, 2>, 4> corner{
                        {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
                    std::vector<Eigen::Vector2d> ends;
                    for (int e = 0; e < 4; ++e)
                    {
                        const auto& a = corner[e];
                        const auto& b = corner[(e + 1) % 4];
                        const double va = at(a[0], a[1]), vb = at(b[0], b[1]);
                        if (!std::isfinite(va) || !std::isfinite(vb) || (va < level) == (vb < level))
                            continue;
                        const double f = (level - va) / (vb - va);
                        ends.emplace_back((a[0] + f * (b[0] - a[0])) * step,
                                          (a[1] + f * (b[1] - a[1])) * step);
                    }
                    for (std::size_t e = 0; e + 1 < ends.size(); e += 2)
                    {
                        cairo_move_to(cr, ends[e].x(), ends[e].y());
                        cairo_line_to(cr, ends[e + 1].x(), ends[e + 1].y());
                    }
                }
            cairo_stroke(cr);
        }
    }

    void Picture::polyline(const std::vector<Eigen::Vector2d>& points, const Colour& colour,
                           double widthPixels)
    {
        if (points.size() < 2)
            return;
        cairo_t* cr = cairo_->context;
        cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
        cairo_set_line_width(cr, widthPixels);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        const Eigen::Vector2d first = toPixel(points.front());
        cairo_move_to(cr, first.x(), first.y());
        for (std::size_t i = 1; i < points.size(); ++i)
        {
            const Eigen::Vector2d p = toPixel(points[i]);
            cairo_line_to(cr, p.x(), p.y());
        }
        cairo_stroke(cr);
    }

    void Picture::dot(const Eigen::Vector2d& p, const Colour& colour, double radiusPixels)
    {
        cairo_t* cr = cairo_->context;
        const Eigen::Vector2d c = toPixel(p);
        cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
        cairo_arc(cr, c.x(), c.y(), radiusPixels, 0, 2 * M_PI);
        cairo_fill(cr);
    }

    void Picture::circle(const Eigen::Vector2d& center, double radius, const Colour& colour,
                         double widthPixels)
    {
        cairo_t* cr = cairo_->context;
        const Eigen::Vector2d c = toPixel(center);
        cairo_new_sub_path(cr);
        cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
        cairo_set_line_width(cr, widthPixels);
        cairo_arc(cr, c.x(), c.y(), radius * scale_, 0, 2 * M_PI);
        cairo_stroke(cr);
    }

    void Picture::rectangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Colour& colour)
    {
        cairo_t* cr = cairo_->context;
        const Eigen::Vector2d p = toPixel(a), q = toPixel(b);
        cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
        cairo_rectangle(cr, std::min(p.x(), q.x()), std::min(p.y(), q.y()), std::abs(q.x() - p.x()),
                        std::abs(q.y() - p.y()));
        cairo_fill(cr);
    }

    void Picture::text(const Eigen::Vector2d& p, const std::string& text, const Colour& colour,
                       double sizePixels, bool vertical)
    {
        cairo_t* cr = cairo_->context;
        const Eigen::Vector2d at = toPixel(p);
        cairo_save(cr);
        cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, sizePixels);
        cairo_move_to(cr, at.x(), at.y());
        if (vertical)
            cairo_rotate(cr, -M_PI / 2);
        cairo_show_text(cr, text.c_str());
        cairo_restore(cr);
    }

    void Picture::label(const std::string& text, const Colour& colour, int line)
    {
        cairo_t* cr = cairo_->context;
        const double size = std::max(12.0, width_ / 40.0);
        cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
        cairo_set_font_size(cr, size);
        cairo_move_to(cr, 8, 8 + size * (1 + 1.25 * line));
        cairo_show_text(cr, text.c_str());
    }

    void Picture::save(const std::string& path) const
    {
        writeFileAtomically(
            path,
            [&](const std::string& temp)
            {
                cairo_surface_flush(cairo_->surface);
                if (cairo_surface_write_to_png(cairo_->surface, temp.c_str()) != CAIRO_STATUS_SUCCESS)
                    throw FileError(path, "cannot write PNG");
            });
    }
}  // namespace ompl_hnt
