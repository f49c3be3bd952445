#include "benchreport.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string_view>
#include <thread>

namespace somod::bench {

std::string describeMachine()
{
    std::string model = "unknown CPU";
    std::ifstream cpu("/proc/cpuinfo");
    for (std::string line; std::getline(cpu, line);)
        if (line.starts_with("model name")) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    double gib = 0;
    std::ifstream memory("/proc/meminfo");
    for (std::string line; std::getline(memory, line);)
        if (line.starts_with("MemTotal:")) {
            gib = std::stod(line.substr(9)) / (1024.0 * 1024.0);
            break;
        }
    char text[256];
    std::snprintf(text, sizeof text, "%u cores, %s, %.0f GiB RAM", std::thread::hardware_concurrency(), model.c_str(),
                  gib);
    return text;
}

std::string today()
{
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[16];
    std::strftime(text, sizeof text, "%Y-%m-%d", &utc);
    return text;
}

Verdict judge(const Comparison& comparison)
{
    const auto measured = [](const std::optional<double>& figure) {
        return figure && std::isfinite(*figure) && *figure > 0;
    };
    Verdict verdict;
    verdict.ran = measured(comparison.ours) && measured(comparison.peer);
    if (!verdict.ran) {
        verdict.met = false;
        return verdict;
    }
    verdict.ratio = *comparison.ours / *comparison.peer;
    if (comparison.target)
        verdict.met = *verdict.ratio <= *comparison.target;
    return verdict;
}

int printReport(const std::string& benchmark, const std::vector<Comparison>& results)
{
    return printReport(std::cout, benchmark, results);
}

int printReport(std::ostream& out, const std::string& benchmark, const std::vector<Comparison>& results)
{
    using Json = nlohmann::ordered_json;
    const auto orNull = [](const auto& value) { return value ? Json(*value) : Json(nullptr); };
    const auto cell = [](const std::optional<double>& value, int decimals) {
        char text[32] = "-";
        if (value)
            std::snprintf(text, sizeof text, "%.*f", decimals, *value);
        return std::string(text);
    };
    char line[512];
    std::snprintf(line, sizeof line, "\n%-58s %12s %12s %8s %8s  %s\n", "case", "ours", "peer", "ratio", "target",
                  "peer");
    out << line;
    Json summary = {{"benchmark", benchmark}, {"date", today()}, {"machine", describeMachine()}};
    auto& list = summary["results"] = Json::array();
    bool allRan = true;
    for (const auto& r : results) {
        const Verdict verdict = judge(r);
        allRan = allRan && verdict.ran;
        const char* remark = !verdict.ran ? "  (did not run: not met)" : verdict.met == false ? "  (target missed)" : "";
        std::snprintf(line, sizeof line, "%-58s %9s %-2s %9s %-2s %8s %8s  %s%s\n", r.name.c_str(),
                      cell(r.ours, 3).c_str(), r.unit.c_str(), cell(r.peer, 3).c_str(), r.unit.c_str(),
                      cell(verdict.ratio, 3).c_str(), cell(r.target, 2).c_str(), r.peerName.c_str(), remark);
        out << line;
        list.push_back({{"case", r.name},
                        {"ours", orNull(r.ours)},
                        {"peer", orNull(r.peer)},
                        {"peer_name", r.peerName},
                        {"unit", r.unit},
                        {"ratio", orNull(verdict.ratio)},
                        {"target", orNull(r.target)},
                        {"met", orNull(verdict.met)}});
    }
    if (!allRan)
        out << "\nsome cases did not run (no figure, or a figure at or below 0): they are not met\n";
    out << summary.dump() << std::endl;
    return allRan ? 0 : 1;
}

bool takeQuickFlag(int& argc, char** argv)
{
    bool quick = false;
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::string_view(argv[i]) == "--quick")
            quick = true;
        else
            argv[kept++] = argv[i];
    }
    argc = kept;
    return quick;
}

}  // namespace somod::bench
