#pragma once

#include <QApplication>
#include <QDir>
#include <QStandardPaths>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <functional>
#include <string>

#include "somod/runtime/scenario.h"

namespace somod::guitest {

inline QString sourcePath(const QString& relative)
{
    return QString(SOMOD_SOURCE_DIR) + "/" + relative;
}

// Saves a picture of `widget` in the build's screenshots folder, to look at.
inline QString screenshot(QWidget* widget, const QString& name)
{
    QDir().mkpath(SOMOD_SCREENSHOTS);
    const QString path = QString(SOMOD_SCREENSHOTS) + "/" + name + ".png";
    widget->grab().save(path);
    return path;
}

// Runs `act` on the modal dialog that appears within the next few seconds (QInputDialog,
// QMessageBox...); gives up after that, so that a dialog that never came cannot reach into
// another test.
inline void whenDialogOpens(std::function<void(QWidget*)> act, int triesLeft = 300)
{
    QTimer::singleShot(10, [act, triesLeft] {
        QWidget* dialog = QApplication::activeModalWidget();
        if (!dialog) {
            if (triesLeft > 0)
                whenDialogOpens(act, triesLeft - 1);
            return;
        }
        act(dialog);
    });
}

// The final state `sotool play` prints for a scenario file (with the articulated test actor, as
// it plays by default), without its newline; empty when the scenario cannot be played.
inline std::string replayedFinalState(const QString& file)
{
    DiagnosticSink sink(file.toStdString());
    auto scenario = runtime::readScenario(file.toStdString(), sink);
    if (!scenario)
        return {};
    runtime::ScenarioPlayer player(std::move(*scenario), {});
    player.useActors(runtime::ScenarioPlayer::Actors::Articulated);
    if (!player.load(sink))
        return {};
    player.play();
    return player.finalState();
}

}  // namespace somod::guitest
