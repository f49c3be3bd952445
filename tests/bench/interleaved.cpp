#include "interleaved.h"

#include <algorithm>
#include <cstdio>

namespace somod::bench {
namespace {

// Collects each run's time per iteration under the name before its "#".
class Collector : public benchmark::BenchmarkReporter {
public:
    bool ReportContext(const Context&) override { return true; }
    void ReportRuns(const std::vector<Run>& runs) override
    {
        for (const auto& run : runs)
            if (!run.error_occurred) {
                const auto& name = run.run_name.function_name;
                times_[name.substr(0, name.find('#'))].push_back(run.GetAdjustedRealTime());
            }
    }
    Medians medians(const char* unit)
    {
        Medians result;
        for (auto& [name, times] : times_) {
            std::sort(times.begin(), times.end());
            const double median = times[times.size() / 2];
            result.set(name, median);
            std::printf("  %-24s %14.4g %s (median of %zu, %.4g to %.4g)\n", name.c_str(), median, unit, times.size(),
                        times.front(), times.back());
        }
        return result;
    }

private:
    std::map<std::string, std::vector<double>> times_;
};

}  // namespace

std::optional<double> Medians::at(const std::string& name) const
{
    const auto it = medians_.find(name);
    return it == medians_.end() ? std::nullopt : std::optional(it->second);
}

std::optional<double> Medians::per(const std::string& name, double count) const
{
    const auto median = at(name);
    return median ? std::optional(*median / count) : std::nullopt;
}

void Interleaved::add(std::string name, std::function<void()> work, double minTime)
{
    add(
        std::move(name),
        [work = std::move(work)](benchmark::State& state) {
            for (auto _ : state)
                work();
        },
        [minTime](benchmark::internal::Benchmark& b) { b.MinTime(minTime); });
}

void Interleaved::add(std::string name, Body body, Setup setup)
{
    items_.push_back({std::move(name), std::move(body), std::move(setup)});
}

Medians Interleaved::run(int repetitions) const
{
    for (int repetition = 0; repetition < repetitions; ++repetition)
        for (const auto& item : items_) {
            auto* b = benchmark::RegisterBenchmark((item.name + "#" + std::to_string(repetition)).c_str(),
                                                   [body = &item.body](benchmark::State& state) { (*body)(state); });
            b->Unit(unit_);
            item.setup(*b);
        }
    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    benchmark::ClearRegisteredBenchmarks();
    const char* unit = unit_ == benchmark::kNanosecond    ? "ns"
                       : unit_ == benchmark::kMicrosecond ? "us"
                       : unit_ == benchmark::kMillisecond ? "ms"
                                                          : "s";
    return collector.medians(unit);
}

}  // namespace somod::bench
