#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace somod::bench {

// One line of a benchmark's result (SPEC.md section 8): ours against a peer (or a floor)
// measured in the same run; ratio = ours / peer, lower is better. A side that did not run has
// no figure.
struct Comparison {
    std::string name;
    std::optional<double> ours;
    std::optional<double> peer;
    std::string peerName;
    std::string unit;
    std::optional<double> target;  // the largest ratio the issue accepts, if it names one
};

// What a comparison shows. A case ran when both figures are there, finite and above 0 (a time
// or a size of 0 or less measures nothing); only then has it a ratio. A case that did not run
// is not met, whatever its target; one that ran is met when it has no target or its ratio is
// at most the target (`met` is empty when there is no target).
struct Verdict {
    bool ran = false;
    std::optional<double> ratio;
    std::optional<bool> met;
};
Verdict judge(const Comparison& comparison);

// "2 cores, <cpu model>, <memory> GiB RAM" for this machine.
std::string describeMachine();

// Today's date as YYYY-MM-DD.
std::string today();

// Prints a table for people, then the one-line JSON summary as the last line. Returns the
// program's exit code: 0 when every case ran, 1 when one did not (a missed target is a
// result, not a failure of the program).
int printReport(const std::string& benchmark, const std::vector<Comparison>& results);
int printReport(std::ostream& out, const std::string& benchmark, const std::vector<Comparison>& results);

// Removes --quick from the arguments; returns whether it was there.
bool takeQuickFlag(int& argc, char** argv);

}  // namespace somod::bench
