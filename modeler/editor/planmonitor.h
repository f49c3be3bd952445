#pragma once

#include <QObject>
#include <QString>
#include <set>
#include <utility>
#include <vector>

namespace somod::editor {

// What a running preview shows in the plan editor (issue 15's live monitor, docs/modeler.md
// "Live monitor"): the instruction each plan thread is at, and the breakpoints the designer set
// in the plan's margin. The preview fills the threads as it plays and reads the breakpoints; the
// behavior editor draws both and toggles breakpoints. Indices are the object's: behavior, and
// instruction in its plan.
class PlanMonitor final : public QObject {
    Q_OBJECT
public:
    struct Thread {
        int behavior = -1;
        int instruction = -1;
        QString label;    // "test1: open_1", "object control"
        QString waiting;  // what it waits for there, or empty
    };
    using QObject::QObject;

    void setThreads(std::vector<Thread> threads);
    const std::vector<Thread>& threads() const { return threads_; }
    // The labels of the threads at (behavior, instruction), "label (waits for ...)".
    QStringList threadsAt(int behavior, int instruction) const;

    bool hasBreakpoint(int behavior, int instruction) const { return breakpoints_.contains({behavior, instruction}); }
    void setBreakpoint(int behavior, int instruction, bool on);
    void toggleBreakpoint(int behavior, int instruction) { setBreakpoint(behavior, instruction, !hasBreakpoint(behavior, instruction)); }
    void clear();
    const std::set<std::pair<int, int>>& breakpoints() const { return breakpoints_; }

signals:
    // The threads moved or a breakpoint changed: what the plan editor draws.
    void changed();

private:
    std::vector<Thread> threads_;
    std::set<std::pair<int, int>> breakpoints_;
};

}  // namespace somod::editor
