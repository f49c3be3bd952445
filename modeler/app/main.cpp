// somod: the smart object modeler.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include "mainwindow.h"
#include "objectview.h"
#include "somod/common/version.h"

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName("somod");
    QApplication::setApplicationName("somod");
    QApplication::setApplicationVersion(QString::fromUtf8(somod::version));  // the project() call's
    QApplication::setWindowIcon(somod::editor::applicationIcon());
    QApplication::setDesktopFileName("somod");  // modeler/somod.desktop: its icon and name on Wayland

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Models smart objects."));
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption recoveryFolder("recovery-folder", QApplication::translate("main", "Where unsaved work is kept."),
                                      "folder");
    parser.addOption(recoveryFolder);
    QCommandLineOption screenshot("screenshot",
                                  QApplication::translate("main", "Save a picture of the window to <file> and quit."),
                                  "file");
    parser.addOption(screenshot);
    parser.addPositionalArgument("file", QApplication::translate("main", "A smart object to open (.so or .json)."));
    parser.process(app);

    somod::editor::MainWindow window(parser.value(recoveryFolder));
    window.show();
    // Work lost in a crash comes first; then the file asked for.
    if (!parser.isSet(screenshot) && window.recoverUnsavedWork()) {
    } else if (!parser.positionalArguments().isEmpty() && !window.openFile(parser.positionalArguments().front())) {
        return 1;
    }
    if (parser.isSet(screenshot)) {
        // Once the window is laid out and painted.
        QTimer::singleShot(300, &window, [&] {
            const bool saved = window.objectView()->grabWithView(&window).save(parser.value(screenshot));
            QApplication::exit(saved ? 0 : 1);
        });
    }
    return app.exec();
}
