#include "ompl_hnt/render/Picture.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

    Margins mapFigureMargins()
    {
        return {40, 190};
    }

    namespace
    {
        void setFont(cairo_t* cr, double size, bool bold)
        {
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                                   bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(cr, size);
        }

        constexpr double kLegendLine = 20;  // pixels per legend entry
        constexpr int kLegendLines = 8;     // the colour bar starts below this many
    }                                       // namespace

    struct Picture::Cairo
    {
        cairo_surface_t* surface = nullptr;
        cairo_t* context = nullptr;
    };

    Picture::Picture(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int maxPixels, Margins margins)
        : lo_(lo), margins_(margins), cairo_(std::make_unique<Cairo>())
    {
        const Eigen::Vector2d extent = hi - lo;
        if (!(extent.minCoeff() > 0) || maxPixels < 16 || maxPixels > 8192)
            throw ArgumentError("picture: empty window or a size outside [16, 8192] pixels");
        scale_ = maxPixels / extent.maxCoeff();
        width_ = std::max(1, static_cast<int>(std::lround(extent.x() * scale_)));
        height_ = std::max(1, static_cast<int>(std::lround(extent.y() * scale_)));
        if (margins.top < 0 || margins.right < 0 || margins.top > 1000 || margins.right > 1000)
            throw ArgumentError("picture: margins outside [0, 1000] pixels");
        cairo_->surface =
            cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_ + margins.right, height_ + margins.top);
        cairo_->context = cairo_create(cairo_->surface);
        cairo_set_source_rgb(cairo_->context, 1, 1, 1);
        cairo_paint(cairo_->context);
    }

    Picture::Picture(const Picture& other)
        : lo_(other.lo_),
          scale_(other.scale_),
          width_(other.width_),
          height_(other.height_),
          margins_(other.margins_),
          cairo_(std::make_unique<Cairo>())
    {
        cairo_surface_flush(other.cairo_->surface);
        cairo_->surface =
            cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_ + margins_.right, height_ + margins_.top);
        cairo_->context = cairo_create(cairo_->surface);
        cairo_set_source_surface(cairo_->context, other.cairo_->surface, 0, 0);
        cairo_paint(cairo_->context);
    }

    Picture::~Picture()
    {
        cairo_destroy(cairo_->context);
        cairo_surface_destroy(cairo_->surface);
    }

    Eigen::Vector2d Picture::toPixel(const Eigen::Vector2d& p) const
    {
        return (p - lo_) * scale_ + Eigen::Vector2d(0, margins_.top);
    }

    void Picture::paint(const std::function<Colour(const Eigen::Vector2d&)>& colourAt)
    {
        cairo_surface_flush(cairo_->surface);
        unsigned char* data = cairo_image_surface_get_data(cairo_->surface);
        const int stride = cairo_image_surface_get_stride(cairo_->surface);
#pragma omp parallel for schedule(dynamic, 8)
        for (int y = 0; y < height_; ++y)
        {
            auto* row = reinterpret_cast<std::uint32_t*>(
                data + static_cast<std::ptrdiff_t>(y + margins_.top) * stride);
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
                                          (a[1] + f * (b[1] - a[1])) * step + margins_.top);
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

    void Picture::disc(const Eigen::Vector2d& center, double radius, const Colour& colour, double opacity)
    {
        cairo_t* cr = cairo_->context;
        const Eigen::Vector2d c = toPixel(center);
        cairo_new_sub_path(cr);
        cairo_set_source_rgba(cr, colour[0], colour[1], colour[2], opacity);
        cairo_arc(cr, c.x(), c.y(), radius * scale_, 0, 2 * M_PI);
        cairo_fill(cr);
    }

    void Picture::polygon(const std::vector<Eigen::Vector2d>& points, const Colour& fill,
                          const Colour& outline)
    {
        if (points.size() < 3)
            return;
        cairo_t* cr = cairo_->context;
        cairo_new_path(cr);
        for (const Eigen::Vector2d& world : points)
        {
            const Eigen::Vector2d p = toPixel(world);
            cairo_line_to(cr, p.x(), p.y());
        }
        cairo_close_path(cr);
        cairo_set_source_rgb(cr, fill[0], fill[1], fill[2]);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, outline[0], outline[1], outline[2]);
        cairo_set_line_width(cr, 1.0);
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
        setFont(cr, sizePixels, false);
        cairo_move_to(cr, at.x(), at.y());
        if (vertical)
            cairo_rotate(cr, -M_PI / 2);
        cairo_show_text(cr, text.c_str());
        cairo_restore(cr);
    }

    void Picture::title(const std::string& text)
    {
        cairo_t* cr = cairo_->context;
        const double size =
            margins_.top > 0 ? std::min(18.0, 0.5 * margins_.top) : std::max(12.0, width_ / 40.0);
        const double ink = margins_.top > 0 ? 0.0 : 1.0;  // black on the white band, white on a drawing
        cairo_set_source_rgb(cr, ink, ink, ink);
        setFont(cr, size, true);
        cairo_move_to(cr, 8, margins_.top > 0 ? 0.5 * (margins_.top + size) - 2 : 8 + size);
        cairo_show_text(cr, text.c_str());
    }

    void Picture::legend(const std::string& text, const Colour& colour, int line)
    {
        cairo_t* cr = cairo_->context;
        const double x = width_ + 10, y = margins_.top + 10 + kLegendLine * line;
        cairo_set_source_rgb(cr, colour[0], colour[1], colour[2]);
        cairo_rectangle(cr, x, y + 4, 22, 5);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);  // outlined, so a white swatch shows on the white band
        cairo_set_line_width(cr, 0.8);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        setFont(cr, 12, false);
        cairo_move_to(cr, x + 28, y + 11);
        cairo_show_text(cr, text.c_str());
    }

    void Picture::colourBar(const std::string& name, double low, double high)
    {
        cairo_t* cr = cairo_->context;
        const double x = width_ + 14, top = margins_.top + 20 + kLegendLine * kLegendLines;
        const double bottom = margins_.top + height_ - 20;
        if (bottom - top < 40)
            return;  // no room beside a very flat drawing
        for (double y = top; y < bottom; y += 1)
        {
            const Colour c = viridis((bottom - y) / (bottom - top));
            cairo_set_source_rgb(cr, c[0], c[1], c[2]);
            cairo_rectangle(cr, x, y, 18, 1.5);
            cairo_fill(cr);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        setFont(cr, 12, false);
        auto tick = [&](double value, double y)
        {
            char text[32];
            std::snprintf(text, sizeof(text), "%.3g", value);
            cairo_move_to(cr, x + 24, y + 4);
            cairo_show_text(cr, text);
        };
        tick(high, top);
        tick(0.5 * (low + high), 0.5 * (top + bottom));
        tick(low, bottom);
        cairo_save(cr);
        cairo_move_to(cr, x + 80, bottom);
        cairo_rotate(cr, -M_PI / 2);
        cairo_show_text(cr, name.c_str());
        cairo_restore(cr);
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
