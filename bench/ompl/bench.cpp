// OMPL side of `readylog bench continuous`: reads the same world file (the subset of TOML
// that readylog writes: [world] and [[circle]] tables) and prints the same figures.
// Usage: bench WORLD.toml ALGO RUNS [SEED]   (ALGO: rrtconnect rrt lazyprm prm rrtstar)
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

struct Circle { double x, y, r; };
struct World {
    double min[2] = {0, 0}, max[2] = {0, 0}, radius = 0, resolution = 0;
    double start[2] = {0, 0}, goal[2] = {0, 0};
    std::vector<Circle> circles;
};

static std::vector<double> numbers(const std::string &v) {
    std::vector<double> out;
    std::string s;
    for (char c : v) s += (c == '[' || c == ']' || c == ',') ? ' ' : c;
    std::istringstream in(s);
    double x;
    while (in >> x) out.push_back(x);
    return out;
}

static bool load(const char *path, World &w) {
    std::ifstream f(path);
    if (!f) { std::fprintf(stderr, "%s: cannot read the world file\n", path); return false; }
    std::string line, section;
    int lineno = 0;
    while (std::getline(f, line)) {
        ++lineno;
        auto hash = line.find('#');
        if (hash != std::string::npos) line = line.substr(0, hash);
        auto b = line.find_first_not_of(" \t\r");
        if (b == std::string::npos) continue;
        line = line.substr(b);
        if (line[0] == '[') {
            section = line;
            if (section.rfind("[[circle]]", 0) == 0) w.circles.push_back({0, 0, 0});
            else if (section.rfind("[world]", 0) != 0) {
                std::fprintf(stderr, "%s:%d: only [world] and [[circle]] tables are supported here\n", path, lineno);
                return false;
            }
            continue;
        }
        auto eq = line.find('=');
        if (eq == std::string::npos) { std::fprintf(stderr, "%s:%d: expected key = value\n", path, lineno); return false; }
        std::string key = line.substr(0, line.find_first_of(" =\t"));
        std::vector<double> v = numbers(line.substr(eq + 1));
        auto need = [&](size_t n) {
            if (v.size() != n) { std::fprintf(stderr, "%s:%d: %s needs %zu numbers\n", path, lineno, key.c_str(), n); return false; }
            return true;
        };
        if (section.rfind("[[circle]]", 0) == 0) {
            if (key == "center") { if (!need(2)) return false; w.circles.back().x = v[0]; w.circles.back().y = v[1]; }
            else if (key == "radius") { if (!need(1)) return false; w.circles.back().r = v[0]; }
        } else {
            double *dst = key == "min" ? w.min : key == "max" ? w.max : key == "start" ? w.start : key == "goal" ? w.goal : nullptr;
            if (dst) { if (!need(2)) return false; dst[0] = v[0]; dst[1] = v[1]; }
            else if (key == "robot_radius") { if (!need(1)) return false; w.radius = v[0]; }
            else if (key == "resolution") { if (!need(1)) return false; w.resolution = v[0]; }
        }
    }
    return true;
}

static double pct(std::vector<double> v, double q) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return v[(size_t)std::llround((v.size() - 1) * q)];
}

int main(int argc, char **argv) {
    if (argc < 4) { std::fprintf(stderr, "usage: %s WORLD.toml ALGO RUNS [SEED]\n", argv[0]); return 2; }
    World w;
    if (!load(argv[1], w)) return 2;
    std::string algo = argv[2];
    int runs = std::atoi(argv[3]);
    ompl::RNG::setSeed(argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 1);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    for (int i = 0; i < 2; ++i) { bounds.setLow(i, w.min[i] + w.radius); bounds.setHigh(i, w.max[i] - w.radius); }
    space->setBounds(bounds);
    unsigned long checks = 0;
    std::vector<double> first, len, slen, sms, nchecks, at10, at100, at1000;
    int ok = 0;
    double straight = std::hypot(w.goal[0] - w.start[0], w.goal[1] - w.start[1]);
    for (int run = 0; run < runs; ++run) {
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker([&](const ob::State *s) {
            ++checks;
            const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
            if (!ss.getSpaceInformation()->satisfiesBounds(s)) return false;
            for (const Circle &c : w.circles) {
                double dx = q[0] - c.x, dy = q[1] - c.y, reach = c.r + w.radius;
                if (dx * dx + dy * dy <= reach * reach) return false;
            }
            return true;
        });
        if (w.resolution > 0)
            ss.getSpaceInformation()->setStateValidityCheckingResolution(w.resolution / space->getMaximumExtent());
        ob::ScopedState<> start(space), goal(space);
        start[0] = w.start[0]; start[1] = w.start[1]; goal[0] = w.goal[0]; goal[1] = w.goal[1];
        ss.setStartAndGoalStates(start, goal);
        auto si = ss.getSpaceInformation();
        ob::PlannerPtr planner;
        if (algo == "rrtconnect") planner = std::make_shared<og::RRTConnect>(si);
        else if (algo == "rrt") planner = std::make_shared<og::RRT>(si);
        else if (algo == "lazyprm") planner = std::make_shared<og::LazyPRM>(si);
        else if (algo == "prm") planner = std::make_shared<og::PRM>(si);
        else if (algo == "rrtstar") planner = std::make_shared<og::RRTstar>(si);
        else { std::fprintf(stderr, "unknown algorithm %s\n", algo.c_str()); return 2; }
        ss.setPlanner(planner);
        auto obj = std::make_shared<ob::PathLengthOptimizationObjective>(si);
        // RRT* optimises for its whole time; the others stop at their first solution (PRM and
        // lazy PRM keep improving until the objective is satisfied, so any cost satisfies).
        obj->setCostThreshold(algo == "rrtstar" ? ob::Cost(0.0) : obj->infiniteCost());
        ss.setOptimizationObjective(obj);
        ss.setup();
        checks = 0;
        auto pdef = ss.getProblemDefinition();
        bool solved = false;
        double t_first = NAN;
        auto t0 = Clock::now();
        if (algo == "rrtstar") {
            pdef->setIntermediateSolutionCallback([&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost) {
                if (std::isnan(t_first)) t_first = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
            });
            double marks[3] = {0.01, 0.1, 1.0};
            std::vector<double> *outs[3] = {&at10, &at100, &at1000};
            for (int m = 0; m < 3; ++m) {
                double left = marks[m] - std::chrono::duration<double>(Clock::now() - t0).count();
                ss.solve(ob::timedPlannerTerminationCondition(std::max(left, 0.0)));
                solved = pdef->hasExactSolution();
                outs[m]->push_back(solved ? pdef->getSolutionPath()->length() / straight : INFINITY);
            }
        } else {
            auto ptc = ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(10.0),
                                                         ob::exactSolnPlannerTerminationCondition(pdef));
            solved = ss.solve(ptc) == ob::PlannerStatus::EXACT_SOLUTION;
            t_first = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }
        if (!solved) continue;
        ++ok;
        nchecks.push_back((double)checks);
        first.push_back(t_first);
        og::PathGeometric path = ss.getSolutionPath();
        len.push_back(path.length());
        og::PathSimplifier simp(si);
        auto t1 = Clock::now();
        simp.shortcutPath(path);
        sms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t1).count());
        slen.push_back(path.length());
    }
    std::printf("ompl %s on %s: %d of %d runs solved\n", algo.c_str(), argv[1], ok, runs);
    std::printf("  time to first solution: median %.4f ms, p10 %.4f ms, p90 %.4f ms\n", pct(first, .5), pct(first, .1), pct(first, .9));
    std::printf("  path length: median %.3f before smoothing, %.3f after\n", pct(len, .5), pct(slen, .5));
    std::printf("  shortcut smoothing: median %.4f ms, p10 %.4f ms, p90 %.4f ms\n", pct(sms, .5), pct(sms, .1), pct(sms, .9));
    std::printf("  validity checks (states%s): median %.0f\n", algo == "rrtstar" ? ", in the whole 1 s" : "", pct(nchecks, .5));
    if (algo == "rrtstar")
        std::printf("  length / straight line (%.3f): %.4f at 10 ms, %.4f at 100 ms, %.4f at 1 s (medians)\n", straight,
                    pct(at10, .5), pct(at100, .5), pct(at1000, .5));
    return 0;
}
