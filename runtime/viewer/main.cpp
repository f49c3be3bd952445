// soview: the runtime viewer (docs/soview.md). Opens a scenario or smart objects and plays them
// with the runtime's Scene; with --frames, --screenshot or --final-state it plays headless (under
// Xvfb), writes what was asked and exits.
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QSaveFile>
#include <QStatusBar>
#include <QTimer>
#include <cstring>
#include <iostream>

#include "somod/common/version.h"
#include "somod/runtime/scenario.h"
#include "scenedrawing.h"
#include "viewerwindow.h"

namespace {

constexpr int usageError = 2;

QString joined(const std::vector<somod::Diagnostic>& diagnostics)
{
    QString text;
    for (const auto& diagnostic : diagnostics)
        text += QString::fromStdString(diagnostic.toString()) + '\n';
    return text;
}

bool writeFile(const QString& path, const QByteArray& bytes)
{
    QSaveFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit();
}

// Whether the command line asks for a headless run (before Qt parses it: the platform is chosen first).
bool asksHeadless(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i)
        for (const char* option : {"--frames", "--screenshot", "--final-state"})
            if (std::strncmp(argv[i], option, std::strlen(option)) == 0)
                return true;
    return false;
}

}  // namespace

int main(int argc, char** argv)
{
    // Headless with no display at all: Qt's offscreen platform, so that the final state is still
    // written (Qt3D draws nothing there: a screenshot then fails with a message; use Xvfb).
    const bool noDisplay = asksHeadless(argc, argv) && qEnvironmentVariableIsEmpty("DISPLAY") &&
                           qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
    if (noDisplay) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        if (qEnvironmentVariableIsEmpty("QT_LOGGING_RULES"))
            qputenv("QT_LOGGING_RULES", "Qt3D.*=false;qt.qpa.*=false");
    }
    QApplication app(argc, argv);
    QApplication::setApplicationName("soview");
    QApplication::setApplicationVersion(QString::fromUtf8(somod::version));
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "The smart object viewer: plays a scenario, or shows smart objects in a row with one actor.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("files", "a scenario (.json), or smart objects (.so, .json)", "FILES...");
    const QCommandLineOption frames("frames", "play headless up to N frames (stopping when the scenario ends), then exit",
                                    "N");
    const QCommandLineOption screenshot("screenshot", "headless: write the window at the end as a PNG", "OUT.png");
    const QCommandLineOption finalState("final-state", "headless: write the final state (as sotool play prints it)",
                                        "OUT.json");
    const QCommandLineOption size("size", "the 3D view's size (default 1280x720)", "WxH", "1280x720");
    parser.addOptions({frames, screenshot, finalState, size});
    parser.process(app);

    const auto fail = [](const QString& message) {
        std::cerr << "soview: " << message.toStdString() << "\n(soview --help lists the arguments and options)\n";
        return usageError;
    };
    const bool headless = parser.isSet(frames) || parser.isSet(screenshot) || parser.isSet(finalState);
    if (parser.positionalArguments().isEmpty() && headless)
        return fail("no file to open");
    bool ok = true;
    const qint64 frameLimit = parser.isSet(frames) ? parser.value(frames).toLongLong(&ok) : -1;
    if (!ok || (parser.isSet(frames) && frameLimit < 0))
        return fail("--frames needs a whole number of frames, 0 or more, not '" + parser.value(frames) + "'");
    const QStringList wh = parser.value(size).split('x');
    int width = 0, height = 0;
    if (wh.size() == 2) {
        width = wh[0].toInt();
        height = wh[1].toInt();
    }
    if (width < 64 || height < 64 || width > 8192 || height > 8192)
        return fail("--size needs WIDTHxHEIGHT between 64 and 8192, not '" + parser.value(size) + "'");

    std::vector<std::filesystem::path> files;
    for (const auto& file : parser.positionalArguments())
        files.emplace_back(file.toStdString());
    somod::viewer::ViewerWindow window;
    if (files.empty()) {  // an empty window: File > Open
        window.show();
        window.setViewSize({width, height});
        window.statusBar()->showMessage("File > Open: a scenario, or smart objects to place in a row");
        return QApplication::exec();
    }
    std::vector<somod::Diagnostic> diagnostics;
    const bool opened = window.open(files, diagnostics);
    if (!opened || somod::hasErrors(diagnostics)) {
        std::cerr << joined(diagnostics).toStdString();
        if (!headless)
            QMessageBox::critical(nullptr, "soview", "soview cannot open what was asked:\n\n" + joined(diagnostics));
        return 1;
    }
    std::cerr << joined(diagnostics).toStdString();  // warnings
    for (const auto& warning : window.drawing().warnings())
        std::cerr << "soview: warning: " << warning.toStdString() << '\n';
    window.show();
    window.setViewSize({width, height});
    if (!headless)
        return QApplication::exec();

    window.playHeadless(frameLimit >= 0 ? frameLimit : window.player().scenario().frames);
    for (const auto& note : window.player().scene().notes())
        std::cerr << "soview: " << note << '\n';
    if (parser.isSet(finalState) &&
        !writeFile(parser.value(finalState), QByteArray::fromStdString(window.player().finalState() + '\n'))) {
        std::cerr << "soview: cannot write the final state to " << parser.value(finalState).toStdString() << '\n';
        return 1;
    }
    if (parser.isSet(screenshot) && noDisplay)
        std::cerr << "soview: no display: the screenshot shows the window without its 3D view (run under xvfb-run)\n";
    if (parser.isSet(screenshot)) {
        const QImage shot = window.grabWithView();
        if (shot.isNull() || !shot.save(parser.value(screenshot), "PNG")) {
            std::cerr << "soview: cannot write the screenshot to " << parser.value(screenshot).toStdString() << '\n';
            return 1;
        }
    }
    return 0;
}
