#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ompl_hnt
{
    /** \brief An RGB colour, components in [0, 1]. */
    using Colour = std::array<double, 3>;

    /** \brief The viridis colour map at t in [0, 1] (clamped): dark blue = slow, yellow = fast. */
    Colour viridis(double t);

    /** \brief Room around the drawing, in pixels: a band above (the title) and one at the right (legend and
        colour bar), white. */
    struct Margins
    {
        int top = 0, right = 0;
    };

    /** \brief The margins of a map figure: a title band above it, legend and colour bar at its right. */
    Margins mapFigureMargins();

    /** \brief A PNG picture of a 2D window of a scene (cairo). World x runs right and world y down, as in
        the map files. Draw in layers: paint() a raster, then contours, lines and dots; with margins, a title,
        a legend and a colour bar outside the drawing. */
    class Picture
    {
      public:
        /** \brief The window [lo, hi] scaled so that its longer side has \e maxPixels pixels, with
            \e margins around it. */
        Picture(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int maxPixels = 800,
                Margins margins = {});
        ~Picture();
        /** \brief A picture of its own holding what \e other has drawn so far (a raster painted once, then
            drawn over in several ways). */
        Picture(const Picture& other);
        Picture& operator=(const Picture&) = delete;

        /** \brief The drawing's size in pixels (the PNG adds the margins). */
        int width() const { return width_; }
        int height() const { return height_; }

        /** \brief Colours every pixel by \e colourAt(world point of its centre); parallel over rows. */
        void paint(const std::function<Colour(const Eigen::Vector2d&)>& colourAt);

        /** \brief Iso-lines of \e value (sampled every \e step pixels, marching squares) at \e levels
            evenly spaced values between its finite minimum and maximum. */
        void contours(const std::function<double(const Eigen::Vector2d&)>& value, int levels,
                      const Colour& colour, int step = 2);

        void polyline(const std::vector<Eigen::Vector2d>& points, const Colour& colour,
                      double widthPixels = 2.0);
        void dot(const Eigen::Vector2d& p, const Colour& colour, double radiusPixels = 5.0);
        /** \brief A circle of world radius \e radius, outlined. */
        void circle(const Eigen::Vector2d& center, double radius, const Colour& colour,
                    double widthPixels = 1.0);
        /** \brief A filled disc of world radius \e radius, \e opacity in [0, 1]. */
        void disc(const Eigen::Vector2d& center, double radius, const Colour& colour, double opacity = 1.0);
        /** \brief A filled polygon through world \e points, outlined in \e outline. */
        void polygon(const std::vector<Eigen::Vector2d>& points, const Colour& fill, const Colour& outline);
        /** \brief A filled axis-aligned rectangle between world corners \e a and \e b. */
        void rectangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Colour& colour);
        /** \brief \e text with its baseline starting at world point \e p, \e sizePixels high; turned a
            quarter anticlockwise when \e vertical. */
        void text(const Eigen::Vector2d& p, const std::string& text, const Colour& colour, double sizePixels,
                  bool vertical = false);
        /** \brief The title, in the top margin (in the drawing's top-left corner without one). */
        void title(const std::string& text);
        /** \brief Legend entry \e line (0 first): a swatch of \e colour and \e text, in the right margin. */
        void legend(const std::string& text, const Colour& colour, int line);
        /** \brief A vertical viridis bar in the right margin, below the legend, from \e low (bottom) to
            \e high (top) of the quantity \e name (with its unit). */
        void colourBar(const std::string& name, double low, double high);

        /** \brief Writes the PNG atomically; throws FileError. */
        void save(const std::string& path) const;

      private:
        Eigen::Vector2d toPixel(const Eigen::Vector2d& p) const;

        struct Cairo;
        Eigen::Vector2d lo_;
        double scale_;        // pixels per world unit
        int width_, height_;  // of the drawing, without the margins
        Margins margins_;
        std::unique_ptr<Cairo> cairo_;
    };
}  // namespace ompl_hnt
