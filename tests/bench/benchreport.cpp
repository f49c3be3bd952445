#include "benchreport.h"

#include <chrono>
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

void printReport(const std::string& benchmark, const std::vector<Comparison>& results)
{
    std::printf("\n%-58s %12s %12s %8s %8s  %s\n", "case", "ours", "peer", "ratio", "target", "peer");
    nlohmann::ordered_json summary = {{"benchmark", benchmark}, {"date", today()}, {"machine", describeMachine()}};
    auto& list = summary["results"] = nlohmann::ordered_json::array();
    for (const auto& r : results) {
        const double ratio = r.peer > 0 ? r.ours / r.peer : 0;
        const bool met = !r.target || ratio <= *r.target;
        char target[16] = "-";
        if (r.target)
            std::snprintf(target, sizeof target, "%.2f", *r.target);
        std::printf("%-58s %9.3f %-2s %9.3f %-2s %8.3f %8s  %s%s\n", r.name.c_str(), r.ours, r.unit.c_str(), r.peer,
                    r.unit.c_str(), ratio, target, r.peerName.c_str(), met ? "" : "  (target missed)");
        nlohmann::ordered_json item = {{"case", r.name},   {"ours", r.ours}, {"peer", r.peer},
                                       {"peer_name", r.peerName}, {"unit", r.unit}, {"ratio", ratio}};
        item["target"] = r.target ? nlohmann::ordered_json(*r.target) : nlohmann::ordered_json(nullptr);
        item["met"] = r.target ? nlohmann::ordered_json(met) : nlohmann::ordered_json(nullptr);
        list.push_back(item);
    }
    std::cout << summary.dump() << std::endl;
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
