// bench_starvertex: the star-vertex mesh of thesis chapter 3 against OpenMesh 9.0 on the same
// meshes (SPEC.md section 8): bytes per triangle of every structure (table 3.2 measured), a
// one-ring pass (a Laplacian smoothing step) against OpenMesh's circulators and against the
// memory-bandwidth floor, dependent chains of travel operators, and building from faces.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "benchreport.h"
#include "floors.h"
#include "interleaved.h"
#include "openmeshpeer.h"
#include "somod/common/mesh/baselines.h"
#include "somod/common/mesh/primitives.h"
#include "somod/common/mesh/starvertex.h"
#include "starvertexkernels.h"

namespace somod::bench {
namespace {

using namespace somod::mesh;

// One benchmark mesh: a torus tiled so that every vertex has degree k.
struct MeshCase {
    Tiling tiling;
    std::uint32_t columns;
    std::uint32_t rows;
    bool shuffled;

    int k() const { return static_cast<int>(tiling); }
    std::size_t vertices() const { return std::size_t{columns} * rows; }
    std::string size() const { return vertices() >= 1'000'000 ? "1M" : std::to_string(vertices() / 1000) + "k"; }
    std::string label() const
    {
        return size() + " vertices, k=" + std::to_string(k()) + (shuffled ? ", shuffled" : ", natural");
    }
};

struct Settings {
    bool quick = false;
    int repetitions = 7;
    double minTime = 0.1;
};

template <typename Mesh>
Mesh build(const IndexedFaceSet& input)
{
    auto result = Mesh::build(input);
    if (!result.ok()) {
        std::fprintf(stderr, "bench_starvertex: %s", result.errorText().c_str());
        std::exit(1);
    }
    return std::move(*result.mesh);
}

// Bytes per triangle of each structure for one k (a torus has 2n triangles).
struct MemoryRow {
    std::size_t vertices = 0;
    std::map<std::string, double> measured;
};

const char* const structures[] = {"general shared-vertex", "triangle shared-vertex", "small directed-edge",
                                  "star-vertex",           "uniform star-vertex",   "compact star-vertex",
                                  "minimal star-vertex",   "OpenMesh 9.0 PolyMesh"};

double formula(const std::string& structure, double k)
{
    const std::map<std::string, double> table = {
        {"general shared-vertex", 22},      {"triangle shared-vertex", 18}, {"small directed-edge", 32},
        {"star-vertex", 10 + 4 * k},        {"uniform star-vertex", 6 + 4 * k},
        {"compact star-vertex", 10 + 2 * k}, {"minimal star-vertex", 6 + 2 * k}};
    const auto it = table.find(structure);
    return it == table.end() ? 0 : it->second;
}

// The fast kernels must compute what the plain one computes, or their times mean nothing.
void checkKernels(const GeneralStarMesh& general, const MinimalStarMesh& minimal, std::vector<Eigen::Vector3f>& out)
{
    std::vector<Eigen::Vector3f> expected(out.size());
    smoothByTravel(general, expected);
    for (const auto* result : {"general", "minimal"}) {
        if (std::string(result) == "general")
            smooth(general, out);
        else
            smooth(minimal, out);
        for (std::size_t v = 0; v < out.size(); ++v)
            if ((out[v] - expected[v]).norm() > 1e-4f * (1.0f + expected[v].norm())) {
                std::fprintf(stderr, "bench_starvertex: the %s kernel is wrong at vertex %zu\n", result, v);
                std::exit(1);
            }
    }
}

class Run {
public:
    explicit Run(Settings settings) : settings_(settings) {}

    void measure(const MeshCase& c);
    int report();

private:
    void measureMemory(const MeshCase& c, const IndexedFaceSet& input, const GeneralStarMesh& general,
                       const OpenMeshPeer& peer);

    Settings settings_;
    std::vector<Comparison> smoothing_, floors_, operators_, building_;
    std::map<int, MemoryRow> memory_;  // by k, from the largest mesh measured
};

void Run::measureMemory(const MeshCase& c, const IndexedFaceSet& input, const GeneralStarMesh& general,
                        const OpenMeshPeer& peer)
{
    auto& row = memory_[c.k()];
    if (row.vertices > c.vertices())
        return;
    row.vertices = c.vertices();
    const double triangles = 2.0 * static_cast<double>(c.vertices());
    const auto perTriangle = [&](std::size_t bytes) { return static_cast<double>(bytes) / triangles; };
    row.measured["general shared-vertex"] =
        perTriangle(SharedVertexMesh(input, SharedVertexMesh::Form::General).memoryBytes());
    row.measured["triangle shared-vertex"] =
        perTriangle(SharedVertexMesh(input, SharedVertexMesh::Form::Triangles).memoryBytes());
    if (c.tiling == Tiling::Triangles)
        row.measured["small directed-edge"] = perTriangle(build<DirectedEdgeMesh>(input).memoryBytes());
    row.measured["star-vertex"] = perTriangle(general.memoryBytes());
    row.measured["uniform star-vertex"] = perTriangle(build<UniformStarMesh>(input).memoryBytes());
    row.measured["compact star-vertex"] = perTriangle(build<CompactStarMesh>(input).memoryBytes());
    row.measured["minimal star-vertex"] = perTriangle(build<MinimalStarMesh>(input).memoryBytes());
    row.measured["OpenMesh 9.0 PolyMesh"] = perTriangle(peer.heapBytes());
}

void Run::measure(const MeshCase& c)
{
    std::printf("\n== %s: generating and building\n", c.label().c_str());
    std::fflush(stdout);
    IndexedFaceSet input = torus(c.tiling, c.columns, c.rows);
    if (c.shuffled)
        input = shuffledVertices(input, 2026);
    const auto heapBefore = heapBytesInUse();
    const auto general = build<GeneralStarMesh>(input);
    const auto heapGeneral = heapBytesInUse() - heapBefore;
    const auto minimal = build<MinimalStarMesh>(input);
    const auto uniform = build<UniformStarMesh>(input);
    const OpenMeshPeer peer(input);
    std::printf("heap bytes held: general star-vertex %zu (its arrays: %zu), OpenMesh %zu\n", heapGeneral,
                general.memoryBytes(), peer.heapBytes());
    measureMemory(c, input, general, peer);

    const auto n = general.vertexCount();
    std::vector<Eigen::Vector3f> out(n);
    // Bytes the general layout's pass must move at least once: offsets, neighbors, positions, output.
    const std::size_t readBytes = 4 * (std::size_t{n} + 1) + 4 * general.travelCount() + 12 * std::size_t{n};
    const std::size_t writeBytes = 12 * std::size_t{n};
    StreamFloor floor(readBytes, writeBytes);
    constexpr std::size_t chain = 1 << 20;
    std::vector<std::uint8_t> turns(chain / 4);
    std::mt19937 random(7);
    std::uniform_int_distribution<int> turn(1, c.k() - 1);  // never straight back
    std::size_t walkOps = 0;
    for (auto& t : turns) {
        t = static_cast<std::uint8_t>(turn(random));
        walkOps += 1 + t;
    }

    checkKernels(general, minimal, out);
    // The neighbours in the order the pass visits them, for the random-gather floor.
    std::vector<std::uint32_t> neighbours;
    neighbours.reserve(general.travelCount());
    for (std::uint32_t v = 0; v < n; ++v) {
        const auto star = general.star(v);
        for (std::uint32_t i = 0; i < star.size(); ++i)
            neighbours.push_back(star[i]);
    }
    const GatherFloor gather(std::move(neighbours), general.positions());
    const auto s = settings_;
    const double time = s.minTime, once = 0.001;  // a build is long enough alone
    Interleaved runs(benchmark::kNanosecond);
    runs.add("smooth_general", [&] { smooth(general, out); benchmark::ClobberMemory(); }, time);
    runs.add("smooth_travel", [&] { smoothByTravel(general, out); benchmark::ClobberMemory(); }, time);
    runs.add("smooth_minimal", [&] { smooth(minimal, out); benchmark::ClobberMemory(); }, time);
    runs.add("smooth_openmesh", [&] { peer.smooth(out); benchmark::ClobberMemory(); }, time);
    runs.add("floor", [&] { benchmark::DoNotOptimize(floor.run()); }, time);
    if (c.shuffled)
        runs.add("gather", [&] { benchmark::DoNotOptimize(gather.run()); }, time);
    runs.add("rot_general", [&] { benchmark::DoNotOptimize(rotChain(general, 0, chain)); }, time);
    runs.add("rot_openmesh", [&] { benchmark::DoNotOptimize(peer.rotChain(0, chain)); }, time);
    runs.add("nxt_general", [&] { benchmark::DoNotOptimize(nxtChain(general, 0, chain)); }, time);
    runs.add("nxt_minimal", [&] { benchmark::DoNotOptimize(nxtChain(minimal, 0, chain)); }, time);
    runs.add("nxt_openmesh", [&] { benchmark::DoNotOptimize(peer.nxtChain(0, chain)); }, time);
    runs.add("sym_general", [&] { benchmark::DoNotOptimize(symChain(general, 0, chain)); }, time);
    runs.add("sym_openmesh", [&] { benchmark::DoNotOptimize(peer.symChain(0, chain)); }, time);
    runs.add("walk_general", [&] { benchmark::DoNotOptimize(walk(general, 0, turns)); }, time);
    runs.add("walk_uniform", [&] { benchmark::DoNotOptimize(walk(uniform, 0, turns)); }, time);
    runs.add("walk_openmesh", [&] { benchmark::DoNotOptimize(peer.walk(0, turns)); }, time);
    const bool timeBuilds = !s.quick || c.vertices() < 1'000'000;
    if (timeBuilds) {
        runs.add("build_general", [&] { benchmark::DoNotOptimize(GeneralStarMesh::build(input)); }, once);
        runs.add("build_openmesh", [&] { const OpenMeshPeer built(input); benchmark::DoNotOptimize(&built); }, once);
    }
    const Medians t = runs.run(s.repetitions);

    const double vertices = n;
    const std::string peerName = OpenMeshPeer::name();
    smoothing_.push_back({"one-ring pass, " + c.label(), t.per("smooth_general", vertices),
                          t.per("smooth_openmesh", vertices), peerName + " vv_range", "ns/vertex", 0.1});
    smoothing_.push_back({"one-ring pass, minimal layout, " + c.label(), t.per("smooth_minimal", vertices),
                          t.per("smooth_openmesh", vertices), peerName + " vv_range", "ns/vertex", 0.1});
    // Like for like: the plain loop any algorithm writes (Travel::rot) against OpenMesh's own plain
    // loop, without the SSE kernel over StarRange that the target above sets against it.
    smoothing_.push_back({"one-ring pass, like for like: Travel::rot loop vs vv_range, " + c.label(),
                          t.per("smooth_travel", vertices), t.per("smooth_openmesh", vertices),
                          peerName + " vv_range", "ns/vertex", std::nullopt});
    const auto floorTime = t.at("floor");
    char floorName[96];
    std::snprintf(floorName, sizeof floorName, "bandwidth floor: %.0f bytes/vertex at %.1f GB/s",
                  static_cast<double>(floor.bytes()) / vertices,
                  floorTime ? static_cast<double>(floor.bytes()) / *floorTime : 0.0);
    floors_.push_back({"one-ring pass vs memory-bandwidth floor, " + c.label(), t.per("smooth_general", vertices),
                       t.per("floor", vertices), floorName, "ns/vertex", 2.0});
    if (c.shuffled) {
        char gatherName[96];
        std::snprintf(gatherName, sizeof gatherName, "random-gather floor: %.1f scattered 12-byte reads/vertex",
                      static_cast<double>(gather.gathers()) / vertices);
        floors_.push_back({"one-ring pass vs random-gather floor, " + c.label(), t.per("smooth_general", vertices),
                           t.per("gather", vertices), gatherName, "ns/vertex", std::nullopt});
    }
    if (c.tiling == Tiling::Triangles || !s.quick) {
        const double ops = chain;
        for (const auto* op : {"rot", "nxt", "sym"})
            operators_.push_back({std::string(op) + " chain, " + c.label(), t.per(std::string(op) + "_general", ops),
                                  t.per(std::string(op) + "_openmesh", ops), peerName + " half-edge handles",
                                  "ns/op", std::nullopt});
        operators_.push_back({"nxt chain, minimal layout (O(d) search), " + c.label(), t.per("nxt_minimal", ops),
                              t.per("nxt_openmesh", ops), peerName + " half-edge handles", "ns/op", std::nullopt});
        const double steps = static_cast<double>(walkOps);
        operators_.push_back({"random walk (sym, 1..k-1 rot), " + c.label(), t.per("walk_general", steps),
                              t.per("walk_openmesh", steps), peerName + " half-edge handles", "ns/op", std::nullopt});
        operators_.push_back({"random walk, uniform layout, " + c.label(), t.per("walk_uniform", steps),
                              t.per("walk_openmesh", steps), peerName + " half-edge handles", "ns/op", std::nullopt});
    }
    if (timeBuilds)
        building_.push_back({"build from faces, " + c.label(), t.per("build_general", 1e6), t.per("build_openmesh", 1e6),
                             peerName + " reserve + add_face", "ms", std::nullopt});
}

int Run::report()
{
    std::printf("\nTable 3.2, measured: bytes per triangle (2n triangles on a torus of n vertices), measured "
                "(thesis formula)\n%-24s", "structure");
    for (const auto& [k, row] : memory_)
        std::printf("   k=%d (%s vertices)  ", k, row.vertices >= 1'000'000 ? "1M" : "100k");
    std::printf("\n");
    for (const auto* structure : structures) {
        std::printf("%-24s", structure);
        for (const auto& [k, row] : memory_) {
            const auto it = row.measured.find(structure);
            const double expected = formula(structure, k);
            char cell[40] = "        -";
            if (it != row.measured.end() && expected > 0)
                std::snprintf(cell, sizeof cell, "%7.2f (%5.1f)", it->second, expected);
            else if (it != row.measured.end())
                std::snprintf(cell, sizeof cell, "%7.2f", it->second);
            std::printf("   %-21s", cell);
        }
        std::printf("\n");
    }

    std::vector<Comparison> results;
    for (const auto& [k, row] : memory_) {
        const std::string size = row.vertices >= 1'000'000 ? "1M" : std::to_string(row.vertices / 1000) + "k";
        for (const auto* layout : {"star-vertex", "uniform star-vertex", "compact star-vertex", "minimal star-vertex"})
            results.push_back({std::string("bytes/triangle, ") + layout + " vs table 3.2, " + size + " vertices, k=" +
                                   std::to_string(k),
                               row.measured.at(layout), formula(layout, k), "the thesis' formula", "B/tri", 1.0});
        for (const auto* layout : {"star-vertex", "uniform star-vertex", "compact star-vertex", "minimal star-vertex"})
            results.push_back({std::string("bytes/triangle, ") + layout + " vs OpenMesh, " + size + " vertices, k=" +
                                   std::to_string(k),
                               row.measured.at(layout), row.measured.at("OpenMesh 9.0 PolyMesh"),
                               "OpenMesh 9.0 PolyMesh (heap bytes)", "B/tri", 0.55});
    }
    for (const auto* list : {&smoothing_, &floors_, &operators_, &building_})
        results.insert(results.end(), list->begin(), list->end());
    return printReport("bench_starvertex", results);
}

}  // namespace
}  // namespace somod::bench

int main(int argc, char** argv)
{
    using namespace somod::bench;
    Settings settings;
    settings.quick = takeQuickFlag(argc, argv);
    if (settings.quick) {
        settings.repetitions = 3;
        settings.minTime = 0.02;
    }
    benchmark::Initialize(&argc, argv);
    const Tiling tilings[] = {Tiling::Hexagons, Tiling::Quads, Tiling::ElongatedTriangles, Tiling::Triangles};
    std::vector<MeshCase> cases;
    for (const auto& [columns, rows] : {std::pair{400u, 250u}, std::pair{1000u, 1000u}}) {
        if (settings.quick && columns == 1000)
            break;
        for (const auto tiling : tilings)
            for (const bool shuffled : {false, true})
                cases.push_back({tiling, columns, rows, shuffled});
    }
    if (settings.quick)  // the largest case of SPEC.md section 8's example, alone
        cases.push_back({Tiling::Triangles, 1000, 1000, true});
    Run run(settings);
    for (const auto& c : cases)
        run.measure(c);
    const int exit = run.report();
    benchmark::Shutdown();
    return exit;
}
