#pragma once

#include <optional>
#include <string>
#include <vector>

namespace somod::bench {

// One line of a benchmark's result (SPEC.md section 8): ours against a peer (or a floor)
// measured in the same run; ratio = ours / peer, lower is better.
struct Comparison {
    std::string name;
    double ours = 0;
    double peer = 0;
    std::string peerName;
    std::string unit;
    std::optional<double> target;  // the largest ratio the issue accepts, if it names one
};

// "2 cores, <cpu model>, <memory> GiB RAM" for this machine.
std::string describeMachine();

// Today's date as YYYY-MM-DD.
std::string today();

// Prints a table for people, then the one-line JSON summary as the last line.
void printReport(const std::string& benchmark, const std::vector<Comparison>& results);

// Removes --quick from the arguments; returns whether it was there.
bool takeQuickFlag(int& argc, char** argv);

}  // namespace somod::bench
