// bench_formats: reading, validating and writing a large smart object (10,000 behaviors,
// 100,000 instructions), against nlohmann::json and simdjson on the same content (SPEC.md
// section 8), run round robin (ours, the peers, ours, ...). The JSON of an object is larger
// than its .so (about 4.9 MB against 3.4 MB), so the reads are compared per megabyte too.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <simdjson.h>
#include <vector>

#include "benchreport.h"
#include "generate.h"
#include "interleaved.h"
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

// `work` timed from cold caches: evicted before each iteration, outside the timed region.
template <typename Work>
void addCold(Interleaved& runs, const std::string& name, double minTime, Work work)
{
    runs.add(
        name,
        [work](benchmark::State& state) {
            for (auto _ : state) {
                state.PauseTiming();
                evictCaches();
                state.ResumeTiming();
                work();
            }
        },
        [minTime](benchmark::internal::Benchmark& b) { b.MinTime(minTime); });
}

double megabytes(const std::string& text)
{
    return static_cast<double>(text.size()) / 1e6;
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
                base.object.behaviors.size(), instructions, megabytes(base.legacyText), megabytes(base.jsonText),
                megabytes(large.legacyText));
    const nlohmann::json dom = nlohmann::json::parse(base.jsonText);

    const simdjson::padded_string padded(base.jsonText);
    simdjson::dom::parser simdParser;  // kept from parse to parse, as its users keep it
    if (const auto error = simdParser.parse(padded).error()) {
        std::fprintf(stderr, "bench_formats: simdjson cannot parse the JSON: %s\n", simdjson::error_message(error));
        return 1;
    }

    const double time = quick ? 0.05 : 0.5;
    Interleaved runs(benchmark::kMillisecond);
    runs.add("legacy_read", [&] { benchmark::DoNotOptimize(LegacyFormat().read(base.legacyText, "bench.so")); }, time);
    runs.add("nlohmann_parse", [&] { benchmark::DoNotOptimize(nlohmann::json::parse(base.jsonText)); }, time);
    runs.add("simdjson_parse", [&] { benchmark::DoNotOptimize(simdParser.parse(padded).error()); }, time);
    runs.add("json_read", [&] { benchmark::DoNotOptimize(JsonFormat().read(base.jsonText, "bench.json")); }, time);
    runs.add("legacy_read_10x", [&] { benchmark::DoNotOptimize(LegacyFormat().read(large.legacyText, "bench.so")); },
             time);
    runs.add("validate", [&] { benchmark::DoNotOptimize(validate(base.object, "bench.so")); }, time);
    addCold(runs, "validate_cold", time, [&] { benchmark::DoNotOptimize(validate(base.object, "bench.so")); });
    addCold(runs, "validate_10x_cold", time, [&] { benchmark::DoNotOptimize(validate(large.object, "bench.so")); });
    runs.add("legacy_write", [&] { benchmark::DoNotOptimize(LegacyFormat().write(base.object, "bench.so")); }, time);
    runs.add("json_write", [&] { benchmark::DoNotOptimize(JsonFormat().write(base.object, "bench.json")); }, time);
    runs.add("nlohmann_dump", [&] { benchmark::DoNotOptimize(dom.dump(2)); }, time);
    const Medians t = runs.run(quick ? 3 : 7);
    benchmark::Shutdown();

    const std::string size = "10k behaviors, 100k instructions";
    const double soMb = megabytes(base.legacyText), jsonMb = megabytes(base.jsonText);
    const std::string nlohmannName = "nlohmann::json::parse 3.11", simdName = "simdjson 3.0 dom::parser::parse";
    return printReport(
        "bench_formats",
        {
            {"legacy .so read to the model vs json::parse of the same JSON, " + size, t.at("legacy_read"),
             t.at("nlohmann_parse"), nlohmannName, "ms", 1.0},
            {"legacy .so read to the model vs json::parse, per megabyte read, " + size,
             t.per("legacy_read", soMb), t.per("nlohmann_parse", jsonMb), nlohmannName, "ms/MB", std::nullopt},
            {"legacy .so read to the model vs simdjson DOM parse of the same JSON, " + size, t.at("legacy_read"),
             t.at("simdjson_parse"), simdName, "ms", std::nullopt},
            {"legacy .so read to the model vs simdjson DOM parse, per megabyte read, " + size,
             t.per("legacy_read", soMb), t.per("simdjson_parse", jsonMb), simdName, "ms/MB", std::nullopt},
            {"JSON read to the model vs json::parse to a DOM, " + size, t.at("json_read"), t.at("nlohmann_parse"),
             nlohmannName, "ms", std::nullopt},
            {"JSON read to the model vs simdjson DOM parse, " + size, t.at("json_read"), t.at("simdjson_parse"),
             simdName, "ms", std::nullopt},
            {"validation from cold caches, 10x the file, time per 1x of size vs 1x", t.per("validate_10x_cold", 10),
             t.at("validate_cold"), "validation of the 1x file (linear floor)", "ms", 1.2},
            {"legacy .so read, 10x the file, time per 1x of size vs 1x", t.per("legacy_read_10x", 10),
             t.at("legacy_read"), "legacy read of the 1x file (linear floor)", "ms", std::nullopt},
            {"legacy .so write vs json::dump of the same content, " + size, t.at("legacy_write"),
             t.at("nlohmann_dump"), "nlohmann::json::dump(2) 3.11", "ms", std::nullopt},
            {"JSON write vs json::dump of the same content, " + size, t.at("json_write"), t.at("nlohmann_dump"),
             "nlohmann::json::dump(2) 3.11", "ms", std::nullopt},
            {"validation, " + size + " (absolute)", t.at("validate"), t.at("legacy_read"),
             "legacy read of the same file", "ms", std::nullopt},
        });
}
