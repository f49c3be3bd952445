// somod as a desktop application: the types Qt gives smart object files, shared libraries and
// other JSON files once resources/mime/somod.xml is in the MIME database, the .desktop file's
// types and icon, the icon's sizes, and the About box.
#include <QDir>
#include <QFile>
#include <QLibraryInfo>
#include <QMessageBox>
#include <QMimeDatabase>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>

#include "guitest.h"
#include "mainwindow.h"
#include "somod/common/version.h"

using namespace somod::editor;
using somod::guitest::sourcePath;

namespace {

const QString legacyType = "application/x-somod-smart-object";
const QString jsonType = "application/x-somod-smart-object+json";

// A MIME database as the system's is once somod is installed with it: freedesktop.org.xml and
// somod.xml in one mime/packages folder, its cache made by update-mime-database, and that folder
// alone in XDG_DATA_DIRS (XDG_DATA_HOME empty), set before Qt looks at any MIME type.
//
// One folder, not somod.xml alone in a folder before /usr/share: Qt 6.4 takes the globs of a
// file name from the first folder that has any, so there *.so would only be ours and the ELF
// library's own glob never seen (and the other way round with /usr/share first). shared-mime-info's
// own readers (GLib) merge the folders; Qt merges the packages of one folder.
struct MimeFolder {
    QTemporaryDir folder;
    QString error;  // why the database could not be made; the tests fail with it

    MimeFolder()
    {
        const QString system = QStandardPaths::locate(QStandardPaths::GenericDataLocation,
                                                      "mime/packages/freedesktop.org.xml");
        const QString tool = QStandardPaths::findExecutable("update-mime-database");
        const QString packages = folder.path() + "/share/mime/packages";
        if (system.isEmpty() || tool.isEmpty()) {
            error = "no freedesktop.org.xml or no update-mime-database: shared-mime-info, which Qt needs, is missing";
            return;
        }
        if (!QDir().mkpath(packages) || !QDir().mkpath(folder.path() + "/home") ||
            !QFile::copy(system, packages + "/freedesktop.org.xml") ||
            !QFile::copy(sourcePath("resources/mime/somod.xml"), packages + "/somod.xml")) {
            error = "cannot fill " + packages;
            return;
        }
        QProcess update;
        update.start(tool, {folder.path() + "/share/mime"});
        if (!update.waitForFinished(60000) || update.exitStatus() != QProcess::NormalExit || update.exitCode() != 0 ||
            !QFile::exists(folder.path() + "/share/mime/mime.cache")) {
            error = "update-mime-database failed: " + QString::fromLocal8Bit(update.readAllStandardError());
            return;
        }
        qputenv("XDG_DATA_DIRS", QFile::encodeName(folder.path() + "/share"));
        qputenv("XDG_DATA_HOME", QFile::encodeName(folder.path() + "/home"));
    }
};

MimeFolder* mimeFolder = nullptr;

QString copied(const QString& from, const QString& to)
{
    const QString path = mimeFolder->folder.path() + "/" + to;
    QFile::remove(path);
    return QFile::copy(from, path) ? path : QString();
}

QString written(const QString& name, const QByteArray& bytes)
{
    const QString path = mimeFolder->folder.path() + "/" + name;
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() ? path : QString();
}

}  // namespace

class DesktopTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY2(mimeFolder->error.isEmpty(), qPrintable(mimeFolder->error)); }

    void qtReadsTheDatabaseWithOurTypes()
    {
        QCOMPARE(QStandardPaths::locateAll(QStandardPaths::GenericDataLocation, "mime",
                                           QStandardPaths::LocateDirectory),
                 QStringList{mimeFolder->folder.path() + "/share/mime"});
        const QMimeDatabase db;
        const QMimeType legacy = db.mimeTypeForName(legacyType);
        QVERIFY(legacy.isValid());
        QCOMPARE(legacy.comment(), QString("Smart object (legacy text)"));
        QCOMPARE(legacy.iconName(), QString("somod"));
        QCOMPARE(legacy.genericIconName(), QString("text-x-generic"));
        QCOMPARE(legacy.globPatterns(), QStringList{"*.so"});
        const QMimeType json = db.mimeTypeForName(jsonType);
        QVERIFY(json.isValid());
        QCOMPARE(json.comment(), QString("Smart object (JSON)"));
        QCOMPARE(json.iconName(), QString("somod"));
        QVERIFY(json.inherits("application/json"));
        QVERIFY(db.mimeTypeForName("application/x-sharedlib").isValid());  // the system's types are there too
    }

    void legacyFilesAreSmartObjects_data()
    {
        QTest::addColumn<QString>("path");
        for (const auto& file : QDir(sourcePath("templates")).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot))
            for (const auto& so : QDir(file.filePath()).entryInfoList({"*.so"}))
                QTest::newRow(qPrintable(so.fileName())) << so.filePath();
        QTest::newRow("golden lift.so") << sourcePath("tests/golden/lift.so");
        // The header after a byte order mark, after comments and blank lines.
        QTest::newRow("bom.so") << written("bom.so", "\xef\xbb\xbfSMART OBJECT DESCRIPTION\nEND\n");
        QTest::newRow("commented.so") << written("commented.so", "# a door\n\nSMART OBJECT DESCRIPTION\nEND\n");
    }
    void legacyFilesAreSmartObjects()
    {
        QFETCH(QString, path);
        QVERIFY(!path.isEmpty());
        const QMimeDatabase db;
        QCOMPARE(db.mimeTypeForFile(path).name(), legacyType);
        // By content alone: a copy with another name, and no name at all.
        QCOMPARE(db.mimeTypeForFile(copied(path, "object-copy")).name(), legacyType);
        QCOMPARE(db.mimeTypeForFile(path, QMimeDatabase::MatchContent).name(), legacyType);
    }

    void jsonFilesAreSmartObjects_data()
    {
        QTest::addColumn<QString>("path");
        for (const auto& file : QDir(sourcePath("tests/golden")).entryInfoList({"*.json"}))
            QTest::newRow(qPrintable(file.fileName())) << file.filePath();
        QTest::newRow("minified") << written("minified.json", R"({"format":"somod","version":1})");
        QTest::newRow("crlf, four spaces") << written("crlf.json", "{\r\n    \"format\": \"somod\",\r\n}");
    }
    void jsonFilesAreSmartObjects()
    {
        QFETCH(QString, path);
        QVERIFY(!path.isEmpty());
        const QMimeDatabase db;
        const QMimeType type = db.mimeTypeForFile(path);
        QCOMPARE(type.name(), jsonType);
        QVERIFY(type.inherits("application/json"));
        QCOMPARE(db.mimeTypeForFile(copied(path, "object-copy")).name(), jsonType);
    }

    // *.so is first a shared library's name: an ELF library, and a GNU ld script (text), stay so.
    void sharedLibrariesStayLibraries()
    {
        const QString qtCore = QLibraryInfo::path(QLibraryInfo::LibrariesPath) + "/libQt6Core.so.6";
        QVERIFY2(QFile::exists(qtCore), qPrintable(qtCore));
        const QMimeDatabase db;
        QCOMPARE(db.mimeTypeForFile(copied(qtCore, "x.so")).name(), QString("application/x-sharedlib"));
        QCOMPARE(db.mimeTypeForFile(written("libncursesw.so", "INPUT(libncursesw.so.6 -ltinfo)\n")).name(),
                 QString("application/x-sharedlib"));
        // A name alone says library.
        QCOMPARE(db.mimeTypeForFile("desk.so", QMimeDatabase::MatchExtension).name(),
                 QString("application/x-sharedlib"));
    }

    // Only our files: any other JSON file is application/json, named so or not.
    void otherJsonStaysJson()
    {
        const QMimeDatabase db;
        for (const auto& path : {written("plain.json", R"({"name": "door", "format": "somod"})"),
                                 written("nested.json", R"({"a": {"format": "somod"}})")}) {
            QVERIFY(!path.isEmpty());
            QCOMPARE(db.mimeTypeForFile(path).name(), QString("application/json"));
            QVERIFY(db.mimeTypeForFile(copied(path, "other-copy")).name() != jsonType);
        }
        QCOMPARE(db.mimeTypeForFile("desk.json", QMimeDatabase::MatchExtension).name(), QString("application/json"));
        // Our JSON Schema mentions somod everywhere, and is a schema (shared-mime-info's own type).
        QCOMPARE(db.mimeTypeForFile(sourcePath("resources/schema/somod-1.schema.json")).name(),
                 QString("application/schema+json"));
    }

    // modeler/somod.desktop names our two types, nothing wider, and our icon.
    void theDesktopFileNamesOurTypesAndIcon()
    {
        QFile file(sourcePath("modeler/somod.desktop"));
        QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
        const QString text = QString::fromUtf8(file.readAll());
        const auto value = [&text](const QString& key) {
            const QRegularExpression line("^" + key + "=(.*)$", QRegularExpression::MultilineOption);
            return line.match(text).captured(1);
        };
        QCOMPARE(value("Icon"), QString("somod"));
        QCOMPARE(value("MimeType").split(';', Qt::SkipEmptyParts), (QStringList{legacyType, jsonType}));
    }

    void theIconHasEverySize()
    {
        const QList<QSize> sizes{{16, 16}, {32, 32}, {48, 48}, {64, 64}, {128, 128}, {256, 256}};
        QList<QSize> available = applicationIcon().availableSizes();
        std::sort(available.begin(), available.end(), [](QSize a, QSize b) { return a.width() < b.width(); });
        QCOMPARE(available, sizes);
        for (const auto size : sizes) {
            const QImage image(sourcePath(QString("resources/icons/somod-%1.png").arg(size.width())));
            QCOMPARE(image.size(), size);
            QCOMPARE(image.pixelColor(0, 0).alpha(), 0);  // drawn on transparency
        }
    }

    void theAboutBoxShowsTheVersionAndTheIcon()
    {
        QTemporaryDir recovery;
        MainWindow window(recovery.path());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.windowIcon().availableSizes().size(), 6);

        QString title;
        QString text;
        QImage icon;
        somod::guitest::whenDialogOpens([&](QWidget* dialog) {
            auto* box = qobject_cast<QMessageBox*>(dialog);
            QVERIFY(box);
            title = box->windowTitle();
            text = box->text();
            icon = box->iconPixmap().toImage();
            somod::guitest::screenshot(box, "about");
            box->accept();
        });
        window.aboutAction()->trigger();  // returns once the box is closed
        QCOMPARE(title, QString("About somod"));
        QVERIFY2(text.contains(QString("somod ") + somod::version), qPrintable(text));
        QCOMPARE(text, aboutText());
        QVERIFY(text.contains("smart object"));
        const QImage ours(":/icons/somod-64.png");
        QVERIFY(!ours.isNull());
        // As the pixmap holds it (premultiplied: the other way round would round semi-transparent pixels).
        QCOMPARE(icon.convertToFormat(QImage::Format_ARGB32_Premultiplied),
                 ours.convertToFormat(QImage::Format_ARGB32_Premultiplied));
    }
};

int main(int argc, char** argv)
{
    MimeFolder folder;  // before anything in Qt reads a MIME type
    mimeFolder = &folder;
    QApplication app(argc, argv);
    QApplication::setOrganizationName("somod-tests");
    QApplication::setApplicationName("somod-desktop-test");
    QSettings().clear();
    DesktopTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "desktop_test.moc"
