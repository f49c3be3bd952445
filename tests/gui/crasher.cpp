// Opens an object in the modeler, edits it, lets autosave write the work, and dies
// without cleaning up, as a crash would. Used by the recovery test.
#include <QApplication>
#include <QTimer>
#include <cstdlib>

#include "edits.h"
#include "mainwindow.h"
#include "recovery.h"

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName("somod-tests");
    if (argc < 3)
        return 2;
    somod::editor::MainWindow window(QString::fromLocal8Bit(argv[1]));
    if (!window.openFile(QString::fromLocal8Bit(argv[2])))
        return 3;
    auto* document = window.document();
    somod::editor::renameFeature(document, somod::FeatureKind::Variable, 0, "door_is_open");
    somod::editor::addFeature(document, somod::FeatureKind::Variable);
    window.recovery()->setDelay(10);
    QTimer::singleShot(500, [] { std::_Exit(9); });  // killed mid-edit
    return app.exec();
}
