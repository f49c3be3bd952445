#include "planmonitor.h"

namespace somod::editor {

void PlanMonitor::setThreads(std::vector<Thread> threads)
{
    const auto same = [](const Thread& a, const Thread& b) {
        return a.behavior == b.behavior && a.instruction == b.instruction && a.label == b.label && a.waiting == b.waiting;
    };
    if (std::equal(threads.begin(), threads.end(), threads_.begin(), threads_.end(), same))
        return;  // the same marks: nothing to draw again (most frames of a long command)
    threads_ = std::move(threads);
    emit changed();
}

QStringList PlanMonitor::threadsAt(int behavior, int instruction) const
{
    QStringList labels;
    for (const auto& thread : threads_)
        if (thread.behavior == behavior && thread.instruction == instruction)
            labels << (thread.waiting.isEmpty() ? thread.label : tr("%1 (waits for %2)").arg(thread.label, thread.waiting));
    return labels;
}

void PlanMonitor::setBreakpoint(int behavior, int instruction, bool on)
{
    if (on == hasBreakpoint(behavior, instruction))
        return;
    if (on)
        breakpoints_.insert({behavior, instruction});
    else
        breakpoints_.erase({behavior, instruction});
    emit changed();
}

void PlanMonitor::clear()
{
    if (threads_.empty() && breakpoints_.empty())
        return;
    threads_.clear();
    breakpoints_.clear();
    emit changed();
}

}  // namespace somod::editor
