#include <gtest/gtest.h>

#include <fstream>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/render/Picture.h"

using namespace ompl_hnt;

TEST(Picture, AMapFigureKeepsTitleLegendAndColourBarOutsideTheDrawing)
{
    test::TempDir dir;
    const Margins margins = mapFigureMargins();
    ASSERT_GT(margins.top, 0);
    ASSERT_GT(margins.right, 0);
    Picture picture(Eigen::Vector2d(0, 0), Eigen::Vector2d(20, 10), 400, margins);
    EXPECT_EQ(picture.width(), 400);
    EXPECT_EQ(picture.height(), 200);
    picture.paint([](const Eigen::Vector2d&) { return Colour{1, 0, 0}; });
    picture.title("a title");
    picture.legend("a path", {0, 0, 1}, 0);
    picture.colourBar("speed", 0.1, 1.0);
    picture.save(dir.path("figure.png"));
    EXPECT_EQ(test::pngSize(dir.path("figure.png")), std::make_pair(400 + margins.right, 200 + margins.top));

    Picture plain(Eigen::Vector2d(0, 0), Eigen::Vector2d(20, 10), 400);
    plain.save(dir.path("plain.png"));
    EXPECT_EQ(test::pngSize(dir.path("plain.png")), std::make_pair(400, 200));
    EXPECT_THROW(Picture(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), 100, Margins{-1, 0}), ArgumentError);
    EXPECT_THROW(plain.save(dir.path("no/such/dir/x.png")), FileError);
}

TEST(Picture, ACopyStartsFromWhatWasDrawnAndIsDrawnOnAlone)
{
    test::TempDir dir;
    Picture original(Eigen::Vector2d(0, 0), Eigen::Vector2d(20, 10), 200, mapFigureMargins());
    original.paint([](const Eigen::Vector2d& p) { return viridis(p.x() / 20); });
    original.colourBar("speed", 0.1, 1.0);
    const Picture copy(original);
    Picture drawnOn(original);
    drawnOn.rectangle(Eigen::Vector2d(2, 2), Eigen::Vector2d(8, 8), {1, 0, 0});
    original.save(dir.path("original.png"));
    copy.save(dir.path("copy.png"));
    drawnOn.save(dir.path("drawn-on.png"));
    EXPECT_EQ(test::fileBytes(dir.path("copy.png")), test::fileBytes(dir.path("original.png")));
    EXPECT_NE(test::fileBytes(dir.path("drawn-on.png")), test::fileBytes(dir.path("original.png")));
    EXPECT_EQ(test::pngSize(dir.path("copy.png")), test::pngSize(dir.path("original.png")));
}
