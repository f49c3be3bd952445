#pragma once

// How bench_view and bench_viewer count the frames Qt3D draws: a frame action on the scene's root
// for `seconds` of wall time, calling `onFrame` at each frame.
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <Qt3DCore/QEntity>
#include <Qt3DLogic/QFrameAction>
#include <functional>

namespace somod::bench {

struct FrameCount {
    int frames = 0;
    double milliseconds = 0;
};

inline FrameCount countFrames(Qt3DCore::QEntity* root, double seconds, const std::function<void()>& onFrame = {})
{
    auto* counter = new Qt3DLogic::QFrameAction;
    FrameCount count;
    QObject::connect(counter, &Qt3DLogic::QFrameAction::triggered, [&](float) {
        ++count.frames;
        if (onFrame)
            onFrame();
    });
    root->addComponent(counter);
    QElapsedTimer timer;
    timer.start();
    QEventLoop loop;
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    count.milliseconds = double(timer.nsecsElapsed()) / 1e6;
    root->removeComponent(counter);
    delete counter;
    return count;
}

}  // namespace somod::bench
