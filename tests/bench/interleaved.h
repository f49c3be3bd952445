#pragma once

// Benchmarks run repetition by repetition, round robin (A1 B1 C1 A2 B2 C2 ...): on a shared
// machine a change of load then falls on both sides of every ratio alike. Each name's median
// is kept; a name that did not run has none, so that its comparison is not met.
#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace somod::bench {

// The median time per iteration of each benchmark, in the unit it was registered with.
class Medians {
public:
    std::optional<double> at(const std::string& name) const;
    // The median divided by `count` (per vertex, per megabyte, ...), when there is one.
    std::optional<double> per(const std::string& name, double count) const;
    void set(const std::string& name, double median) { medians_[name] = median; }

private:
    std::map<std::string, double> medians_;
};

class Interleaved {
public:
    // What a repetition runs: the whole benchmark body, so that it may time by hand.
    using Body = std::function<void(benchmark::State&)>;
    // Sets a repetition up (unit, minimum time, iterations, manual time) after registering.
    using Setup = std::function<void(benchmark::internal::Benchmark&)>;

    explicit Interleaved(benchmark::TimeUnit unit) : unit_(unit) {}

    // `work` once per iteration, repeated for at least `minTime` seconds.
    void add(std::string name, std::function<void()> work, double minTime);
    void add(std::string name, Body body, Setup setup);

    // Registers every benchmark `repetitions` times round robin, runs them, prints each name's
    // median and range, and forgets them (so the next Interleaved starts afresh).
    Medians run(int repetitions) const;

private:
    struct Item {
        std::string name;
        Body body;
        Setup setup;
    };
    benchmark::TimeUnit unit_;
    std::vector<Item> items_;
};

}  // namespace somod::bench
