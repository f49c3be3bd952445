// bench_formats: reading, validating and writing a large smart object (10,000 behaviors,
// 100,000 instructions), against nlohmann::json on the same content (SPEC.md section 8).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <vector>
#include <nlohmann/json.hpp>

#include "benchreport.h"
#include "generate.h"
#include "somod/common/validator.h"
#include "somod/formats/jsonformat.h"
#include "somod/formats/legacyformat.h"

namespace somod::bench {
namespace {

// One size of the test object in both formats.
struct Sample {
    SmartObject object;
    std::string legacyText;
    std::string jsonText;
};

Sample makeSample(std::size_t behaviors)
{
    Sample sample;
    sample.object = generateObject(behaviors, 10);
    sample.legacyText = LegacyFormat().write(sample.object, "bench.so").bytes;
    sample.jsonText = JsonFormat().write(sample.object, "bench.json").bytes;
    // Bench what a user reads: the model as a reader gives it, with its locations.
    sample.object = *LegacyFormat().read(sample.legacyText, "bench.so").object;
    return sample;
}

// Keeps the median of each benchmark's repetitions, by name.
class Collector : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override
    {
        for (const auto& run : runs)
            if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median")
                medians[run.run_name.function_name] = run.GetAdjustedRealTime();
        ConsoleReporter::ReportRuns(runs);
    }
    std::map<std::string, double> medians;
};

// Evicts the caches by writing a buffer larger than them, outside the timed region, so that
// a small and a large input are both measured from memory, as after a read.
void evictCaches()
{
    static std::vector<char> buffer(std::size_t{512} << 20);
    static char round = 0;
    ++round;
    for (std::size_t i = 0; i < buffer.size(); i += 64)
        buffer[i] = round;
    benchmark::ClobberMemory();
}

template <typename Work>
void add(const std::string& name, bool quick, Work work, bool cold = false)
{
    benchmark::RegisterBenchmark(name.c_str(), [work, cold](benchmark::State& state) {
        for (auto _ : state) {
            if (cold) {
                state.PauseTiming();
                evictCaches();
                state.ResumeTiming();
            }
            work();
        }
    })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(quick ? 0.05 : 0.5)
        ->Repetitions(quick ? 3 : 7)
        ->ReportAggregatesOnly(true);
}

}  // namespace
}  // namespace somod::bench

int main(int argc, char** argv)
{
    using namespace somod;
    using namespace somod::bench;
    const bool quick = takeQuickFlag(argc, argv);
    benchmark::Initialize(&argc, argv);

    const Sample base = makeSample(10'000);
    const Sample large = makeSample(100'000);
    std::size_t instructions = 0;
    for (const auto& behavior : base.object.behaviors)
        instructions += behavior.plan.size();
    std::printf("object: %zu behaviors, %zu instructions; .so %.1f MB, JSON %.1f MB (10x: .so %.1f MB)\n",
                base.object.behaviors.size(), instructions, static_cast<double>(base.legacyText.size()) / 1e6,
                static_cast<double>(base.jsonText.size()) / 1e6, static_cast<double>(large.legacyText.size()) / 1e6);
    const nlohmann::json dom = nlohmann::json::parse(base.jsonText);

    add("legacy_read", quick, [&] { benchmark::DoNotOptimize(LegacyFormat().read(base.legacyText, "bench.so")); });
    add("legacy_read_10x", quick, [&] { benchmark::DoNotOptimize(LegacyFormat().read(large.legacyText, "bench.so")); });
    add("json_read", quick, [&] { benchmark::DoNotOptimize(JsonFormat().read(base.jsonText, "bench.json")); });
    add("nlohmann_parse", quick, [&] { benchmark::DoNotOptimize(nlohmann::json::parse(base.jsonText)); });
    add("validate", quick, [&] { benchmark::DoNotOptimize(validate(base.object, "bench.so")); });
    add("validate_cold", quick, [&] { benchmark::DoNotOptimize(validate(base.object, "bench.so")); }, true);
    add("validate_10x_cold", quick, [&] { benchmark::DoNotOptimize(validate(large.object, "bench.so")); }, true);
    add("legacy_write", quick, [&] { benchmark::DoNotOptimize(LegacyFormat().write(base.object, "bench.so")); });
    add("json_write", quick, [&] { benchmark::DoNotOptimize(JsonFormat().write(base.object, "bench.json")); });
    add("nlohmann_dump", quick, [&] { benchmark::DoNotOptimize(dom.dump(2)); });

    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    benchmark::Shutdown();
    auto& t = collector.medians;
    const std::string size = "10k behaviors, 100k instructions";
    printReport("bench_formats",
                {
                    {"legacy .so read to the model vs json::parse of the same JSON, " + size, t["legacy_read"],
                     t["nlohmann_parse"], "nlohmann::json::parse 3.11", "ms", 1.0},
                    {"JSON read to the model vs json::parse to a DOM, " + size, t["json_read"], t["nlohmann_parse"],
                     "nlohmann::json::parse 3.11", "ms", std::nullopt},
                    {"validation from cold caches, 10x the file, time per 1x of size vs 1x", t["validate_10x_cold"] / 10,
                     t["validate_cold"], "validation of the 1x file (linear floor)", "ms", 1.2},
                    {"legacy .so read, 10x the file, time per 1x of size vs 1x", t["legacy_read_10x"] / 10,
                     t["legacy_read"], "legacy read of the 1x file (linear floor)", "ms", std::nullopt},
                    {"legacy .so write vs json::dump of the same content, " + size, t["legacy_write"],
                     t["nlohmann_dump"], "nlohmann::json::dump(2) 3.11", "ms", std::nullopt},
                    {"JSON write vs json::dump of the same content, " + size, t["json_write"], t["nlohmann_dump"],
                     "nlohmann::json::dump(2) 3.11", "ms", std::nullopt},
                    {"validation, " + size + " (absolute)", t["validate"], t["legacy_read"],
                     "legacy read of the same file", "ms", std::nullopt},
                });
    return 0;
}
