// soview: the runtime viewer (docs/soview.md). Opens a scenario or smart objects and plays them
// with the runtime's Scene; with --frames, --screenshot or --final-state it plays headless (under
// Xvfb), writes what was asked and exits. With --script it runs an aglib script while drawing it.
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QSaveFile>
#include <QStatusBar>
#include <QTimer>
#include <cstring>
#include <iostream>
#include <optional>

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

// The window as a PNG (nothing to do for an empty path); false when it cannot be written.
bool writeScreenshot(somod::viewer::ViewerWindow& window, const QString& path)
{
    if (path.isEmpty())
        return true;
    if (QGuiApplication::platformName() == "offscreen")
        std::cerr << "soview: no display: the screenshot shows the window without its 3D view (run under xvfb-run)\n";
    const QImage shot = window.grabWithView();
    if (shot.isNull() || !shot.save(path, "PNG")) {
        std::cerr << "soview: cannot write the screenshot to " << path.toStdString() << '\n';
        return false;
    }
    return true;
}

// soview --script FILE.py [ARGS...]: the script run while drawn; headless (`frames` given) it
// plays unpaced to its end or to the frame limit, writes the screenshot and exits 1 when it raised.
int runScript(somod::viewer::ViewerWindow& window, const std::filesystem::path& script, const QStringList& arguments,
              const QSize& size, std::optional<qint64> frames, const QString& screenshot)
{
    std::error_code error;
    if (!std::filesystem::is_regular_file(script, error)) {
        std::cerr << "soview: cannot read the script " << script.string() << ": there is no such file\n";
        return 1;
    }
    std::vector<std::string> args;
    for (const auto& arg : arguments)
        args.push_back(arg.toStdString());
    window.startPython(script, std::move(args));
    window.show();
    window.setViewSize(size);
    if (!frames) {
        QTimer::singleShot(0, &window, [&window] { window.runScript(); });
        return QApplication::exec();
    }
    const bool ran = window.runScriptHeadless(*frames >= 0 ? *frames : 15000);
    if (!writeScreenshot(window, screenshot))
        return 1;
    return ran ? 0 : 1;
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
    parser.addPositionalArgument("files",
                                 "a scenario (.json), or smart objects (.so, .json); with --script, the script's own "
                                 "arguments (cmdline(); after -- when they start with -)",
                                 "FILES...|ARGS...");
    const QCommandLineOption frames("frames", "play headless up to N frames (stopping when the scenario ends), then exit",
                                    "N");
    const QCommandLineOption screenshot("screenshot", "headless: write the window at the end as a PNG", "OUT.png");
    const QCommandLineOption finalState("final-state", "headless: write the final state (as sotool play prints it)",
                                        "OUT.json");
    const QCommandLineOption size("size", "the 3D view's size (default 1280x720)", "WxH", "1280x720");
    const QCommandLineOption script("script", "run an aglib script (Python) while drawing it; the Python console "
                                              "then acts on its world",
                                    "FILE.py");
    parser.addOptions({frames, screenshot, finalState, size, script});
    parser.process(app);

    const auto fail = [](const QString& message) {
        std::cerr << "soview: " << message.toStdString() << "\n(soview --help lists the arguments and options)\n";
        return usageError;
    };
    const bool headless = parser.isSet(frames) || parser.isSet(screenshot) || parser.isSet(finalState);
    if (parser.positionalArguments().isEmpty() && headless && !parser.isSet(script))
        return fail("no file to open");
    if (parser.isSet(script) && parser.isSet(finalState))
        return fail("--final-state is a scenario's: a script prints what it wants to know");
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

    somod::viewer::ViewerWindow window;
    if (parser.isSet(script))
        return runScript(window, parser.value(script).toStdString(), parser.positionalArguments(), {width, height},
                         headless ? std::optional<qint64>(frameLimit) : std::nullopt, parser.value(screenshot));
    std::vector<std::filesystem::path> files;
    for (const auto& file : parser.positionalArguments())
        files.emplace_back(file.toStdString());
    if (files.empty()) {  // a world of its own for the Python console, and File > Open
        window.startPython();
        window.show();
        window.setViewSize({width, height});
        window.play();
        window.statusBar()->showMessage("File > Open: a scenario, or smart objects to place in a row; or Python below");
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
    return writeScreenshot(window, parser.value(screenshot)) ? 0 : 1;
}
