#pragma once

#include <QApplication>
#include <QDir>
#include <QStandardPaths>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <functional>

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

}  // namespace somod::guitest
