// ompl-hnt: the command-line face of ompl_hnt. Exit codes: 0 success, 2 bad input or usage, 1 a bug.
#include <ompl/util/Console.h>

#include <iostream>

#include "Commands.h"
#include "NumberChecks.h"
#include "Suggestions.h"
#include "ompl_hnt/Error.h"

int main(int argc, char** argv)
{
    CLI::App app{
        "ompl-hnt: hierarchical neural time fields (H-NTFields) for OMPL.\n"
        "Scenes are Moving AI .map files, JSON scene files, or generators such as "
        "gen:rooms2d?rows=3&cols=3&seed=1 and gen:building3d?floors=2&rows=2&cols=2&seed=1."};
    app.require_subcommand(1);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl_hnt::cli::addInfoCommand(app);
    ompl_hnt::cli::addFmmCommand(app);
    ompl_hnt::cli::addRoadmapCommand(app);
    ompl_hnt::cli::addTrainCommand(app);
    ompl_hnt::cli::addEvalCommand(app);
    ompl_hnt::cli::addRenderCommand(app);
    ompl_hnt::cli::addPlanCommand(app);
    ompl_hnt::cli::addBenchCommand(app);
    ompl_hnt::cli::addDemoCommand(app);
    try
    {
        ompl_hnt::cli::checkEveryOptionHasHelp(app);
        ompl_hnt::cli::checkEveryNumber(app);
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError& e)
    {
        if (e.get_exit_code() == 0)  // --help
            return app.exit(e);
        std::cerr << "ompl-hnt: error: " << e.what() << "\nRun with --help for more information.\n";
        ompl_hnt::cli::printParseHints(app, argc, argv);
        return 2;
    }
    catch (const ompl_hnt::Error& e)
    {
        std::cerr << "ompl-hnt: error: " << e.what() << "\n";
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << "ompl-hnt: internal error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
