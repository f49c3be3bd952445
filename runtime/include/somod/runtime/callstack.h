#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace somod::runtime {

// Where a plan thread is in one behavior it runs.
struct CallFrame {
    std::uint32_t behavior = 0;
    std::uint32_t pc = 0;
    bool tail = false;  // replaced its caller (a DoBh that was the caller's last instruction)
};

// A plan thread's behaviors, the one running last: the innermost `inlineDepth` frames
// in the object, deeper ones (a recursion) on the heap.
// (The scheduler reads the innermost frame of every thread it runs: kept in the thread's
// own cache lines, it is not one more dependent miss on memory of its own, as a vector's
// elements were. Three frames hold the templates' deepest plans, enter > go_1_2 > open.)
class CallStack {
public:
    static constexpr std::uint32_t inlineDepth = 3;

    CallFrame& back() { return size_ <= inlineDepth ? inline_[size_ - 1] : deeper_[size_ - 1 - inlineDepth]; }
    const CallFrame& back() const
    {
        return size_ <= inlineDepth ? inline_[size_ - 1] : deeper_[size_ - 1 - inlineDepth];
    }
    void push_back(const CallFrame& frame)
    {
        if (size_ < inlineDepth)
            inline_[size_] = frame;
        else
            deeper_.push_back(frame);
        ++size_;
    }
    void pop_back()
    {
        --size_;
        if (size_ >= inlineDepth)
            deeper_.pop_back();
    }
    // Empties the stack, keeping the memory of the deeper frames for the next thread.
    void clear()
    {
        size_ = 0;
        deeper_.clear();
    }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

private:
    std::array<CallFrame, inlineDepth> inline_{};
    std::uint32_t size_ = 0;
    std::vector<CallFrame> deeper_;
};

}  // namespace somod::runtime
