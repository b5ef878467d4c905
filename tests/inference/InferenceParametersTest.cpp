#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/inference/InferenceOptions.h"

using namespace ompl_hnt;

namespace
{
    std::string number(double v)
    {
        char text[32];
        std::snprintf(text, sizeof text, "%g", v);
        return text;
    }

    /** The README's row of parameter \e p: name, default, range, meaning. */
    std::string readmeRow(const InferenceParameter& p)
    {
        const std::string range = p.isBoolean() ? "0, 1" : number(p.low) + " – " + number(p.high);
        return "| `" + std::string(p.name) + "` | " + number(p.value(InferenceOptions{})) + " | " + range +
               " | " + p.meaning + " |";
    }

    std::string readme()
    {
        std::ifstream in(std::string(OMPL_HNT_SOURCE_DIR) + "/README.md");
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }
}  // namespace

TEST(InferenceParameters, TheDefaultsLieInTheirRangesAndTheCheckRefusesEachEnd)
{
    EXPECT_NO_THROW(InferenceOptions{}.check());
    for (const InferenceParameter& p : inferenceParameters())
    {
        const double v = p.value(InferenceOptions{});
        EXPECT_GE(v, p.low) << p.name;
        EXPECT_LE(v, p.high) << p.name;
        EXPECT_EQ(&inferenceParameter(p.name), &p);
    }
    InferenceOptions o;
    o.samples = 1;
    EXPECT_THROW(o.check(), ArgumentError);
    o = {};
    o.noise = 0.001;
    EXPECT_THROW(o.check(), ArgumentError);
    o = {};
    o.temperature = 1000;
    EXPECT_THROW(o.check(), ArgumentError);
    o = {};
    o.step = std::nan("");
    EXPECT_THROW(o.check(), ArgumentError);
    o = {};
    o.maxSteps = 100001;
    EXPECT_THROW(o.check(), ArgumentError);
    o = {};
    o.relaxSweeps = 0;
    o.patience = 1000;
    o.rescuePatience = 1;
    EXPECT_NO_THROW(o.check());
    EXPECT_THROW(inferenceParameter("sample"), ArgumentError);
}

TEST(InferenceParameters, RangesAreOmplsRangeStrings)
{
    EXPECT_EQ(inferenceParameter("samples").range(), "2:1:4096");
    EXPECT_EQ(inferenceParameter("noise").range(), "0.01:0.01:10");
    EXPECT_EQ(inferenceParameter("shortcut").range(), "0,1");
}

TEST(InferenceParameters, TheReadmeTableIsTheTable)
{
    const std::string text = readme();
    ASSERT_FALSE(text.empty());
    for (const InferenceParameter& p : inferenceParameters())
        EXPECT_NE(text.find(readmeRow(p)), std::string::npos) << "README.md lacks the row\n" << readmeRow(p);
}
