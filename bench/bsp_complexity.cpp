// volfuse_bsp_bench: BSP tree complexity and build time against the number of volumes,
// issue 3 benchmark (a) after thesis 002 Figure 4.3. For every placement (dense, sparse;
// optionally `enclosed`, the thesis' sparse scene inside one big volume), both
// plane-selection schemes and each volume count 1..--max-volumes, it builds the tree over
// --scenes random box scenes and prints a markdown table of the mean nodes, leaves,
// fragments and polygons and the mean and max build time, then the growth exponents (the
// least-squares slope of log mean nodes, and of log mean build time, against log count
// over counts --fit-from..max). --csv writes the table's rows for bench/plot_bsp.py.
//
// Scenes are deterministic: scene s of count n and placement p comes from its own seed
// (p, n, s), so both schemes see the same scenes, every run sees the same scenes, and a
// larger --scenes only adds scenes. A scene's build time is the fastest of --repeats
// builds (the machine may be shared); all times are BspStats::build_ms, milliseconds.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <volfuse/error.hpp>

#include "fusion/bsp.hpp"
#include "fusion/random_scenes.hpp"

namespace {

using namespace volfuse::fusion;

struct Options {
    int max_volumes = 16;
    int scenes = 20;
    int repeats = 3;
    int fit_from = 4;
    std::vector<std::string> placements{"dense", "sparse"};
    std::string csv;
};

// One table row: the statistics of one (placement, scheme, count) over all its scenes.
struct Row {
    std::string placement;
    PlaneScheme scheme = PlaneScheme::fast;
    int volumes = 0;
    int scenes = 0;
    double nodes = 0, leaves = 0, fragments = 0, polygons = 0; // means over the scenes
    int nodes_max = 0;
    double ms_mean = 0, ms_max = 0; // per scene: fastest of the repeats
};

const std::map<std::string, Density> kPlacements = {
    {"dense", Density::dense}, {"sparse", Density::sparse}, {"enclosed", Density::enclosed}};

const char* scheme_name(PlaneScheme s) {
    return s == PlaneScheme::fast ? "fast" : "min-complexity";
}

std::vector<ConvexPolyhedron> scene(Density density, int placement_index, int count, int s) {
    std::seed_seq seq{20090531, placement_index, count, s};
    std::mt19937_64 rng(seq);
    std::vector<ConvexPolyhedron> shapes = shapes_of(random_boxes(rng, count, density, false));
#ifndef NDEBUG
    if (density == Density::enclosed)
        for (const ConvexPolyhedron& p : shapes) {
            const Bounds3 b = p.bounds(), big = shapes[0].bounds();
            assert(glm::all(glm::greaterThanEqual(b.lo, big.lo)) &&
                   glm::all(glm::lessThanEqual(b.hi, big.hi)) &&
                   "scene(): an enclosed scene's box sticks out of box 0");
        }
#endif
    return shapes;
}

Row measure(const std::string& placement, int placement_index, PlaneScheme scheme, int count,
            const Options& o) {
    Row row{placement, scheme, count, o.scenes};
    const std::vector<int> ids = iota_ids(std::size_t(count));
    for (int s = 0; s < o.scenes; ++s) {
        const auto shapes = scene(kPlacements.at(placement), placement_index, count, s);
        BspStats first;
        double best_ms = 1e300;
        for (int r = 0; r < o.repeats; ++r) {
            const BspStats st = BspTree::build(shapes, ids, {scheme}).stats();
            if (r == 0)
                first = st;
            assert(st.nodes == first.nodes && "measure(): the build is not deterministic");
            best_ms = std::min(best_ms, st.build_ms);
        }
        row.nodes += first.nodes;
        row.leaves += first.leaves;
        row.fragments += double(first.fragments);
        row.polygons += double(first.polygons);
        row.nodes_max = std::max(row.nodes_max, first.nodes);
        row.ms_mean += best_ms;
        row.ms_max = std::max(row.ms_max, best_ms);
    }
    for (double* v : {&row.nodes, &row.leaves, &row.fragments, &row.polygons, &row.ms_mean})
        *v /= o.scenes;
    return row;
}

// Least-squares slope of log(y) against log(x); NaN with fewer than two points.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = x.size();
    if (n < 2)
        return std::nan("");
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double lx = std::log(x[i]), ly = std::log(std::max(y[i], 1e-12));
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The rows of one placement and scheme, in count order.
std::vector<const Row*> series(const std::vector<Row>& rows, const std::string& placement,
                               PlaneScheme scheme) {
    std::vector<const Row*> out;
    for (const Row& r : rows)
        if (r.placement == placement && r.scheme == scheme)
            out.push_back(&r);
    return out;
}

void print_table(const std::vector<Row>& rows, const Options& o) {
    std::printf("BSP tree complexity and build time: %d scenes per count, build time the "
                "fastest of %d builds per scene.\n\n",
                o.scenes, o.repeats);
    std::printf("| placement | scheme | volumes | nodes | leaves | fragments | polygons | "
                "mean ms | max ms |\n");
    std::printf("|---|---|--:|--:|--:|--:|--:|--:|--:|\n");
    for (const Row& r : rows)
        std::printf("| %s | %s | %d | %.1f | %.1f | %.1f | %.1f | %.3f | %.3f |\n",
                    r.placement.c_str(), scheme_name(r.scheme), r.volumes, r.nodes, r.leaves,
                    r.fragments, r.polygons, r.ms_mean, r.ms_max);
}

void print_exponents(const std::vector<Row>& rows, const Options& o) {
    std::printf("\nGrowth exponents: least-squares slope of log(mean) against log(volumes) "
                "over volumes %d..%d (thesis 002: nodes ~ volumes^3 for dense scenes).\n\n",
                o.fit_from, o.max_volumes);
    std::printf("| placement | scheme | nodes exponent | build-time exponent |\n");
    std::printf("|---|---|--:|--:|\n");
    for (const std::string& p : o.placements)
        for (PlaneScheme s : {PlaneScheme::fast, PlaneScheme::minimum_complexity}) {
            std::vector<double> n, nodes, ms;
            for (const Row* r : series(rows, p, s))
                if (r->volumes >= o.fit_from) {
                    n.push_back(r->volumes);
                    nodes.push_back(r->nodes);
                    ms.push_back(r->ms_mean);
                }
            std::printf("| %s | %s | %.2f | %.2f |\n", p.c_str(), scheme_name(s),
                        log_log_slope(n, nodes), log_log_slope(n, ms));
        }
}

// The targets, said plainly: the largest dense count's build time (< 20 ms at 16)
// and, for each sparse-like placement, at how many counts min-complexity has fewer nodes.
void print_summary(const std::vector<Row>& rows, const Options& o) {
    std::printf("\n");
    for (const std::string& p : o.placements) {
        const auto fast = series(rows, p, PlaneScheme::fast);
        const auto minc = series(rows, p, PlaneScheme::minimum_complexity);
        if (p == "dense")
            for (const auto& s : {fast, minc})
                std::printf("- dense, %d volumes, %s: build %.2f ms mean, %.2f ms max "
                            "(issue 3 target: < 20 ms)\n",
                            s.back()->volumes, scheme_name(s.back()->scheme), s.back()->ms_mean,
                            s.back()->ms_max);
        int fewer = 0, counted = 0;
        for (std::size_t i = 0; i < fast.size(); ++i)
            if (fast[i]->volumes >= 3) { // 1 and 2 boxes leave no choice worth counting
                ++counted;
                fewer += minc[i]->nodes < fast[i]->nodes;
            }
        std::printf("- %s: min-complexity has fewer mean nodes than fast at %d of %d counts "
                    "(3..%d); at %d volumes %.1f vs %.1f\n",
                    p.c_str(), fewer, counted, o.max_volumes, fast.back()->volumes,
                    minc.back()->nodes, fast.back()->nodes);
    }
}

void write_csv(const std::vector<Row>& rows, const std::string& path) {
    std::ostringstream s;
    s << "placement,scheme,volumes,scenes,nodes_mean,nodes_max,leaves_mean,fragments_mean,"
         "polygons_mean,build_ms_mean,build_ms_max\n";
    for (const Row& r : rows)
        s << r.placement << ',' << scheme_name(r.scheme) << ',' << r.volumes << ',' << r.scenes
          << ',' << r.nodes << ',' << r.nodes_max << ',' << r.leaves << ',' << r.fragments << ','
          << r.polygons << ',' << r.ms_mean << ',' << r.ms_max << '\n';
    std::ofstream f(path);
    if (!(f << s.str()) || !f.flush())
        throw volfuse::InputError(path, "cannot write the CSV file");
}

int run(const Options& o) {
    std::vector<Row> rows;
    for (const std::string& p : o.placements) {
        const int index = int(std::distance(kPlacements.begin(), kPlacements.find(p)));
        for (PlaneScheme s : {PlaneScheme::fast, PlaneScheme::minimum_complexity})
            for (int n = 1; n <= o.max_volumes; ++n)
                rows.push_back(measure(p, index, s, n, o));
    }
    if (!o.csv.empty())
        write_csv(rows, o.csv);
    print_table(rows, o);
    print_exponents(rows, o);
    print_summary(rows, o);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"volfuse_bsp_bench: BSP tree complexity and build time against the number "
                 "of volumes (thesis 002 Figure 4.3)",
                 "volfuse_bsp_bench"};
    Options o;
    app.add_option("--max-volumes", o.max_volumes, "Largest volume count (counts 1..N)")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    app.add_option("--scenes", o.scenes, "Random scenes per count")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    app.add_option("--repeats", o.repeats, "Builds per scene; its time is the fastest")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    app.add_option("--fit-from", o.fit_from, "Smallest count in the growth-exponent fit")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    app.add_option("--placements", o.placements, "Comma-separated: dense, sparse, enclosed")
        ->delimiter(',')
        ->check(CLI::IsMember({"dense", "sparse", "enclosed"}))
        ->capture_default_str();
    app.add_option("--csv", o.csv, "Write the rows as CSV (for bench/plot_bsp.py)")
        ->type_name("PATH");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e); // usage errors exit non-zero with CLI11's message
    }
    try {
        return run(o);
    } catch (const volfuse::InputError& e) {
        std::cerr << "volfuse_bsp_bench: " << e.what() << "\n";
        return 1;
    }
}
